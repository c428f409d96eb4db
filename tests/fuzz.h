/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the libFuzzer targets (tests/fuzz_case.c, tests/fuzz_vv.c; make fuzz) share: the
   input as text, the names it is parsed under, and the property of every error. */
#ifndef FUZZ_H
#define FUZZ_H

#include <ctype.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "status.h"

/* libFuzzer's entry points, each target's own */
int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A name under $CASE_FUZZ_ROOT, where make fuzz puts copies of the reference/ ini files
   (relative includes resolve there, never into the user's folders); /nonexistent
   without it. The parsers only read files. */
static void fuzz_name(char *buf, size_t len, const char *rel)
{
	const char *root = getenv("CASE_FUZZ_ROOT");
	snprintf(buf, len, "%s/%s", root && *root ? root : "/nonexistent", rel);
}

/* The input as a string to be freed (a NUL inside ends it, as for a string); NULL for an
   input larger than a case file may be, which is refused before parsing */
static char *fuzz_text(const uint8_t *data, size_t size)
{
	if (size > CASE_MAX_BYTES)
		return NULL;
	char *text = malloc(size + 1);
	if (!text)
		abort();
	memcpy(text, data, size);
	text[size] = '\0';
	return text;
}

/* The lines of text, as libinih counts them */
static long fuzz_lines(const char *text)
{
	long n = 0;
	for (const char *p = text; *p; n++) {
		const char *e = strchr(p, '\n');
		p = e ? e + 1 : p + strlen(p);
	}
	return n;
}

static void fuzz_fail(const char *why, const char *msg, const char *text)
{
	fprintf(stderr, "%s\n--- message:\n%s\n--- text:\n%s\n", why, msg, text);
	abort();
}

/* "NAME:LINE" at at: a line of text, and the key the message names after it one the
   text holds */
static void fuzz_check_line(const char *at, const char *msg, const char *text)
{
	if (*at != ':' || !isdigit((unsigned char)at[1]))
		return;
	char *end;
	long line = strtol(at + 1, &end, 10);
	if (line < 1 || line > fuzz_lines(text))
		fuzz_fail("the error names a line the text does not have", msg, text);
	const char *k = strstr(end, "key '");
	if (k) {
		char key[256];
		k += strlen("key '");
		snprintf(key, sizeof key, "%.*s", (int)strcspn(k, "'"), k);
		if (!strstr(text, key))
			fuzz_fail("the error names a key the text does not have", msg, text);
	}
}

/* An error of a parser run on text under name: a message that names the file, first
   ("NAME: ..." or "NAME:LINE: ..."), or, for an error in a file it includes, last
   ("... (included from NAME:LINE)"); the line and the key it names are the text's. */
static void fuzz_check_error(const struct mpf_error *err, const char *name, const char *text)
{
	const char *msg = err->msg;
	if (!memchr(msg, '\0', sizeof err->msg) || !msg[0])
		abort(); /* an error without a message */
	size_t n = strlen(name);
	if (strncmp(msg, name, n) == 0 && msg[n] == ':') {
		fuzz_check_line(msg + n, msg, text);
		return;
	}
	char tail[4200];
	int tn = snprintf(tail, sizeof tail, " (included from %s:", name);
	const char *t = NULL;
	for (const char *p = strstr(msg, tail); p; p = strstr(p + 1, tail))
		t = p;
	char *end = NULL;
	long line = t ? strtol(t + tn, &end, 10) : 0;
	if (!t || end == t + tn || strcmp(end, ")") != 0)
		fuzz_fail("the error does not name the file", msg, text);
	if (line < 1 || line > fuzz_lines(text))
		fuzz_fail("the error names a line the text does not have", msg, text);
}

#endif
