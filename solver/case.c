/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Reading case files (case.h): the file's guards, its text parsed by libinih, the
   sections and includes, the --set overrides, and the messages that name file, line
   and key. Each key's value goes through the key table (case_keys.c). */
#include "case.h"
#include "case_keys.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

struct parse_ctx {
	struct case_params *c;
	const char *file;
	struct mpf_error *err;
	char msg[600]; /* first handler error, without its line */
	int have_msg, nested, depth, override;
	unsigned char cleared[sizeof((struct case_params *)0)->given]; /* --set: case_key_set's */
};

static int handler_error(struct parse_ctx *x, const char *name, const char *fmt, const char *detail)
{
	if (!x->have_msg) {
		char d[400];
		snprintf(d, sizeof d, fmt, detail);
		snprintf(x->msg, sizeof x->msg, "key '%s': %s", name, d);
		x->have_msg = 1;
	}
	return 0;
}

static int parse_text(struct parse_ctx *x, const char *name, const char *text);

static int set_key(struct parse_ctx *x, const char *name, const char *value)
{
	char d[CASE_KEY_MSG];
	if (case_key_set(x->c, name, value, x->override ? x->cleared : NULL, d))
		return 1;
	return handler_error(x, name, "%s", d);
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
	struct parse_ctx *x = user;
	if (strcmp(section, "verify") == 0)
		return 1; /* the harness's section */
	if (section[0] && strcmp(section, "case") != 0)
		return handler_error(x, name, "unknown section [%s] (use [case] or [verify])", section);
	if (strcmp(name, "include") == 0) {
		if (x->depth >= 8)
			return handler_error(x, name, "includes nested too deeply at '%s'", value);
		char path[4096];
		const char *slash = strrchr(x->file, '/');
		if (value[0] != '/' && slash)
			snprintf(path, sizeof path, "%.*s/%s", (int)(slash - x->file), x->file, value);
		else
			snprintf(path, sizeof path, "%s", value);
		char why[300];
		char *text = case_read_file(path, why, sizeof why);
		if (!text)
			return handler_error(x, name, "%s", why);
		struct parse_ctx in = *x;
		in.depth = x->depth + 1;
		in.have_msg = 0;
		int st = parse_text(&in, path, text);
		free(text);
		if (st != MPF_OK) {
			x->nested = 1;
			x->have_msg = 1;
			return 0;
		}
		return 1;
	}
	return set_key(x, name, value);
}

static int report(struct parse_ctx *x, const char *file, int rc)
{
	if (rc == 0)
		return MPF_OK;
	if (rc == -2)
		return mpf_fail(x->err, MPF_ENOMEM, "%s: out of memory while parsing", file);
	if (x->nested) {
		/* the included file's message is already in err; say where it was included */
		char tail[200];
		snprintf(tail, sizeof tail, " (included from %s:%d)", file, rc);
		strncat(x->err->msg, tail, sizeof x->err->msg - strlen(x->err->msg) - 1);
		return x->err->code;
	}
	if (x->have_msg)
		return mpf_fail(x->err, MPF_EINPUT, "%s:%d: %s", file, rc, x->msg);
	return mpf_fail(x->err, MPF_EINPUT, "%s:%d: syntax error (expected 'key = value', '# comment' or '[section]')",
			file, rc);
}

char *case_read_file(const char *path, char *why, size_t whylen)
{
	/* O_NONBLOCK: opening a FIFO must not wait for a writer; fstat on the open file
	   (not stat on the name) so that what is checked is what is read */
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0) {
		snprintf(why, whylen, "cannot open '%s': %s", path, strerror(errno));
		return NULL;
	}
	struct stat sb;
	char *text = NULL;
	if (fstat(fd, &sb) != 0) {
		snprintf(why, whylen, "cannot open '%s': %s", path, strerror(errno));
	} else if (!S_ISREG(sb.st_mode)) {
		snprintf(why, whylen, "'%s' is not a regular file (%s)", path,
			 S_ISDIR(sb.st_mode)    ? "a directory"
			 : S_ISFIFO(sb.st_mode) ? "a FIFO"
			 : S_ISCHR(sb.st_mode)  ? "a character device"
			 : S_ISBLK(sb.st_mode)  ? "a block device"
			 : S_ISSOCK(sb.st_mode) ? "a socket"
						: "a special file");
	} else if (sb.st_size > CASE_MAX_BYTES) {
		snprintf(why, whylen, "'%s' is larger than %d bytes: not a case file", path, CASE_MAX_BYTES);
	} else {
		/* read at most one byte past the bound: a file that grows is refused too;
		   the buffer starts at the file's size (0 for /proc files) and doubles */
		size_t cap = (size_t)sb.st_size + 1, n = 0;
		text = malloc(cap + 1);
		for (;;) {
			if (!text) {
				snprintf(why, whylen, "'%s': out of memory", path);
				break;
			}
			if (n == cap) {
				cap = cap * 2 > CASE_MAX_BYTES + 1 ? CASE_MAX_BYTES + 1 : cap * 2;
				char *t = realloc(text, cap + 1);
				if (!t) {
					free(text);
					text = NULL;
					continue;
				}
				text = t;
			}
			ssize_t got = read(fd, text + n, cap - n);
			if (got < 0 && errno == EINTR)
				continue;
			if (got <= 0) {
				if (got < 0) {
					snprintf(why, whylen, "cannot read case file '%s': %s", path, strerror(errno));
					free(text);
					text = NULL;
				}
				break;
			}
			n += (size_t)got;
			if (n > CASE_MAX_BYTES) {
				snprintf(why, whylen, "'%s' is larger than %d bytes: not a case file", path,
					 CASE_MAX_BYTES);
				free(text);
				text = NULL;
				break;
			}
		}
		if (text) {
			text[n] = '\0';
			if (memchr(text, '\0', n)) {
				snprintf(why, whylen, "'%s' holds a NUL byte: not a text file", path);
				free(text);
				text = NULL;
			}
		}
	}
	close(fd);
	return text;
}

int case_check_lines(const char *text, const char *name, struct mpf_error *err)
{
	int line = 1;
	for (const char *p = text; *p; line++) {
		const char *e = strchr(p, '\n');
		size_t len = e ? (size_t)(e - p) : strlen(p);
		if (len > CASE_MAX_LINE) {
			const char *eq = memchr(p, '=', len);
			const char *k0 = p, *k1 = eq ? eq : p;
			while (k0 < k1 && isspace((unsigned char)*k0))
				k0++;
			while (k1 > k0 && isspace((unsigned char)k1[-1]))
				k1--;
			if (k1 > k0)
				return mpf_fail(err, MPF_EINPUT, "%s:%d: key '%.*s': line longer than %d characters",
						name, line, (int)(k1 - k0 > 60 ? 60 : k1 - k0), k0, CASE_MAX_LINE);
			return mpf_fail(err, MPF_EINPUT, "%s:%d: line longer than %d characters", name, line,
					CASE_MAX_LINE);
		}
		p += len + (e != NULL);
	}
	return MPF_OK;
}

static int parse_text(struct parse_ctx *x, const char *name, const char *text)
{
	int st = case_check_lines(text, name, x->err);
	if (st)
		return st;
	x->file = name;
	return report(x, name, ini_parse_string(text, handler, x));
}

int case_load_string(struct case_params *c, const char *text, const char *name, struct mpf_error *err)
{
	struct parse_ctx x = { .c = c, .file = name, .err = err };
	int st = parse_text(&x, name, text);
	return st ? st : case_finish(c, name, err);
}

int case_load(struct case_params *c, const char *path, const char *const *overrides, int noverrides,
	      struct mpf_error *err)
{
	struct parse_ctx x = { .c = c, .err = err };
	char why[300];
	char *text = case_read_file(path, why, sizeof why);
	if (!text)
		return mpf_fail(err, MPF_EINPUT, "%s", why);
	int st = parse_text(&x, path, text);
	free(text);
	if (st)
		return st;
	x.override = 1;
	for (int i = 0; i < noverrides; i++) {
		const char *eq = strchr(overrides[i], '=');
		if (!eq)
			return mpf_fail(err, MPF_EINPUT, "--set '%s': expected key=value", overrides[i]);
		char name[128], value[512];
		snprintf(name, sizeof name, "%.*s", (int)(eq - overrides[i]), overrides[i]);
		snprintf(value, sizeof value, "%s", eq + 1);
		/* trim blanks around the key and value */
		char *n0 = name, *v0 = value;
		while (isspace((unsigned char)*n0))
			n0++;
		for (char *e = n0 + strlen(n0); e > n0 && isspace((unsigned char)e[-1]);)
			*--e = 0;
		while (isspace((unsigned char)*v0))
			v0++;
		for (char *e = v0 + strlen(v0); e > v0 && isspace((unsigned char)e[-1]);)
			*--e = 0;
		x.have_msg = 0;
		if (!set_key(&x, n0, v0))
			return mpf_fail(err, MPF_EINPUT, "--set '%s': %s", overrides[i], x.msg);
	}
	return case_finish(c, path, err);
}

int case_parse(struct case_params *c, const char *path, struct mpf_error *err)
{
	struct parse_ctx x = { .c = c, .err = err };
	char why[300];
	char *text = case_read_file(path, why, sizeof why);
	if (!text)
		return mpf_fail(err, MPF_EINPUT, "%s", why);
	int st = parse_text(&x, path, text);
	free(text);
	return st;
}
