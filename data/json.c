/* SPDX-License-Identifier: GPL-3.0-or-later */
/* JSON reading and writing with json-c: results.json (written by the harness), run.json
   (read here), and whatever else the suite exchanges as JSON. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"
#include "output.h"

struct json_object *data_json_num(double v)
{
	if (!isfinite(v))
		return NULL; /* json-c writes a NULL member as null */
	/* %.10g, as every number of results.json has been written: the report reads them
	   back, and ten digits keep its values stable against round-off in the last bits */
	char b[32];
	snprintf(b, sizeof b, "%.10g", v);
	return json_object_new_double_s(strtod(b, NULL), b);
}

struct json_object *data_json_nums(const double *v, size_t n)
{
	struct json_object *a = json_object_new_array();
	for (size_t i = 0; a && i < n; i++)
		json_object_array_add(a, data_json_num(v[i]));
	return a;
}

void data_json_add(struct json_object *o, const char *key, struct json_object *v)
{
	if (key)
		json_object_object_add(o, key, v);
	else
		json_object_array_add(o, v);
}

void data_json_add_num(struct json_object *o, const char *key, double v)
{
	data_json_add(o, key, data_json_num(v));
}

void data_json_add_nums(struct json_object *o, const char *key, const double *v, size_t n)
{
	data_json_add(o, key, data_json_nums(v, n));
}

void data_json_add_str(struct json_object *o, const char *key, const char *s)
{
	data_json_add(o, key, json_object_new_string(s ? s : ""));
}

void data_json_add_bool(struct json_object *o, const char *key, int b)
{
	data_json_add(o, key, json_object_new_boolean(b != 0));
}

struct json_object *data_json_add_object(struct json_object *o, const char *key)
{
	struct json_object *c = json_object_new_object();
	data_json_add(o, key, c);
	return c;
}

struct json_object *data_json_add_array(struct json_object *o, const char *key)
{
	struct json_object *c = json_object_new_array();
	data_json_add(o, key, c);
	return c;
}

int data_json_write(const char *path, struct json_object *o, struct mpf_error *err)
{
	const char *text = json_object_to_json_string_ext(o, JSON_C_TO_STRING_PRETTY | JSON_C_TO_STRING_SPACED |
								     JSON_C_TO_STRING_NOSLASHESCAPE);
	if (!text)
		return mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
	/* atomic: a temporary file beside path, renamed when complete, so that
	   a later reader never sees half a results.json */
	struct output_file out;
	int st = output_open(&out, path, err);
	if (st)
		return st;
	fputs(text, out.f);
	fputc('\n', out.f);
	return output_commit(&out, err);
}

int data_json_read(const char *path, struct json_object **o, struct mpf_error *err)
{
	*o = NULL;
	FILE *f = fopen(path, "rb");
	if (!f)
		return mpf_fail(err, MPF_EIO, "%s: cannot open", path);
	size_t len = 0, cap = 1 << 14;
	char *b = malloc(cap);
	while (b && (len += fread(b + len, 1, cap - len, f)) == cap) {
		char *w = realloc(b, cap *= 2);
		if (!w)
			free(b);
		b = w;
	}
	fclose(f);
	if (!b)
		return mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
	struct json_tokener *tk = json_tokener_new();
	if (!tk) {
		free(b);
		return mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
	}
	struct json_object *v = json_tokener_parse_ex(tk, b, (int)len);
	enum json_tokener_error je = json_tokener_get_error(tk);
	size_t end = json_tokener_get_parse_end(tk);
	int st = MPF_OK;
	if (je == json_tokener_continue)
		je = json_tokener_error_parse_eof; /* the text stopped inside a value */
	if (!v || je != json_tokener_success) {
		long line = 1;
		for (size_t i = 0; i < end && i < len; i++)
			line += b[i] == '\n';
		st = mpf_fail(err, MPF_EIO, "%s:%ld: unreadable JSON (%s)", path, line, json_tokener_error_desc(je));
	} else if (!json_object_is_type(v, json_type_object))
		st = mpf_fail(err, MPF_EIO, "%s:1: not a JSON object", path);
	else {
		for (size_t i = end; i < len && !st; i++)
			if (!strchr(" \t\r\n", b[i])) {
				long line = 1;
				for (size_t k = 0; k < i; k++)
					line += b[k] == '\n';
				st = mpf_fail(err, MPF_EIO, "%s:%ld: text after the JSON object", path, line);
			}
	}
	json_tokener_free(tk);
	free(b);
	if (st)
		json_object_put(v);
	else
		*o = v;
	return st;
}

struct json_object *data_json_get(struct json_object *o, const char *path)
{
	while (o && *path) {
		char key[256];
		size_t n = strcspn(path, ".");
		struct json_object *v = NULL;
		if (n >= sizeof key || !json_object_is_type(o, json_type_object))
			return NULL;
		memcpy(key, path, n);
		key[n] = 0;
		if (!json_object_object_get_ex(o, key, &v))
			return NULL;
		o = v;
		path += n + (path[n] == '.');
	}
	return o;
}
