/* SPDX-License-Identifier: GPL-3.0-or-later */
/* run.json, as solver/mpf.c writes it at the end of a run (or at its failure). */
#include <math.h>
#include <string.h>

#include "data.h"

static double num(struct json_object *o, const char *key)
{
	struct json_object *v;
	if (!json_object_object_get_ex(o, key, &v) ||
	    !(json_object_is_type(v, json_type_double) || json_object_is_type(v, json_type_int)))
		return NAN;
	return json_object_get_double(v);
}

static void str(struct json_object *o, const char *key, char *dst, size_t cap)
{
	struct json_object *v;
	dst[0] = 0;
	if (json_object_object_get_ex(o, key, &v) && json_object_is_type(v, json_type_string))
		snprintf(dst, cap, "%s", json_object_get_string(v));
}

int data_run_read(const char *path, struct data_run *r, struct mpf_error *err)
{
	memset(r, 0, sizeof *r);
	r->wall_s = r->t = r->t_settled = NAN;
	struct json_object *o;
	int st = data_json_read(path, &o, err);
	if (st)
		return st;
	str(o, "name", r->name, sizeof r->name);
	str(o, "status", r->status, sizeof r->status);
	str(o, "message", r->message, sizeof r->message);
	str(o, "end", r->end, sizeof r->end);
	r->wall_s = num(o, "wall_s");
	r->t_settled = num(o, "t_settled");
	r->t = num(o, "t");
	double v;
	r->particles = isfinite(v = num(o, "particles")) ? (long)v : 0;
	r->fluid = isfinite(v = num(o, "fluid")) ? (long)v : 0;
	r->steps = isfinite(v = num(o, "steps")) ? (long)v : 0;
	json_object_put(o);
	return MPF_OK;
}
