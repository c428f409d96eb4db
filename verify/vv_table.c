/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reference tables of the gate (vv.h: struct vv_table): reference/gate.ini, whose
   keys are fixed, and reference/paper.ini, read with libinih into "[section] key = value"
   entries, and looked up by section and key. */
#include <fnmatch.h>
#include <ini.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vv.h"

struct tctx {
	struct vv_table *t;
	const char *const *allowed; /* "section.key" patterns (fnmatch), NULL: any */
	char msg[300];
};

static int thandler(void *user, const char *sec, const char *key, const char *val)
{
	struct tctx *x = user;
	struct vv_table *t = x->t;
	if (x->allowed) {
		char full[128];
		snprintf(full, sizeof full, "%s.%s", sec, key);
		int ok = 0;
		for (const char *const *p = x->allowed; *p && !ok; p++)
			ok = fnmatch(*p, full, 0) == 0;
		if (!ok) {
			if (!x->msg[0])
				snprintf(x->msg, sizeof x->msg, "unknown key '%s' in section [%s]", key, sec);
			return 0;
		}
	}
	if (t->n == VV_MAX_ENTRIES || strlen(sec) >= sizeof t->sec[0] || strlen(key) >= sizeof t->key[0] ||
	    strlen(val) >= sizeof t->val[0]) {
		if (!x->msg[0])
			snprintf(x->msg, sizeof x->msg, "key '%s': too many entries or too long", key);
		return 0;
	}
	strcpy(t->sec[t->n], sec);
	strcpy(t->key[t->n], key);
	strcpy(t->val[t->n++], val);
	return 1;
}

int vv_table_load_text(struct vv_table *t, const char *text, const char *name, struct mpf_error *err)
{
	/* gate.ini has a fixed set of keys; paper.ini is a table of numbers by benchmark */
	static const char *const gate_keys[] = { "regression.enforced",
						 "regression.k_sd",
						 "regression.rel_floor",
						 "regression.alpha",
						 "regression.max_rel",
						 "consistency.enforced",
						 "consistency.benchmarks",
						 "consistency.max_over_min",
						 "consistency.subsets",
						 "consistency_energy.enforced",
						 "consistency_energy.benchmarks",
						 "consistency_energy.subsets",
						 "theory.enforced",
						 "theory.subsets",
						 "theory.benchmarks",
						 "theory.starts",
						 "reproduction.enforced",
						 "reproduction.benchmarks",
						 "expected.full.*",
						 "expected.ci.*",
						 NULL };
	const char *base = strrchr(name, '/');
	memset(t, 0, sizeof *t);
	struct tctx x = { .t = t, .allowed = strcmp(base ? base + 1 : name, "gate.ini") ? NULL : gate_keys };
	/* a line past libinih's buffer would be read as two, its tail as a key */
	int st = case_check_lines(text, name, err);
	if (st)
		return st;
	int rc = ini_parse_string(text, thandler, &x);
	if (rc)
		return mpf_fail(err, MPF_EINPUT, "%s:%d: %s", name, rc, x.msg[0] ? x.msg : "syntax error");
	return MPF_OK;
}

int vv_table_load(struct vv_table *t, const char *path, struct mpf_error *err)
{
	/* read as the solver reads its case files (a regular file of bounded size, never
	   waiting on a FIFO), then parsed from the text */
	char why[300];
	char *text = case_read_file(path, why, sizeof why);
	if (!text) {
		memset(t, 0, sizeof *t);
		return mpf_fail(err, MPF_EIO, "%s", why);
	}
	int st = vv_table_load_text(t, text, path, err);
	free(text);
	return st;
}

const char *vv_table_get(const struct vv_table *t, const char *sec, const char *key)
{
	for (int i = 0; i < t->n; i++)
		if (strcmp(t->sec[i], sec) == 0 && strcmp(t->key[i], key) == 0)
			return t->val[i];
	return NULL;
}

double vv_table_num(const struct vv_table *t, const char *sec, const char *key)
{
	const char *v = vv_table_get(t, sec, key);
	char *end;
	double d = v ? strtod(v, &end) : NAN;
	return v && end != v ? d : NAN;
}
