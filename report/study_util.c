/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, what the study's sections share (study.h): the models' titles, causes
   of failure, gnuplot names, the analysis' arrays and the rows they name. */
#include <stdio.h>
#include <string.h>

#include <json-c/json.h>

#include "latex.h"
#include "study.h"

/* the titles of vv_study_known, in its order */
static const char *const KNOWN_TITLE[VV_STUDY_NKNOWN] = { "many-body", "pairwise (Kondo et al.\\ 2007)",
							  "Tartakovsky--Meakin", "CSF" };

void study_title(FILE *f, const char *model)
{
	for (size_t k = 0; k < VV_STUDY_NKNOWN; k++)
		if (vv_study_is(model, vv_study_known[k])) {
			fputs(KNOWN_TITLE[k], f);
			return;
		}
	tex_text(f, model);
}

/* a cause of failure as the report says it: "nan" is the state's NaN, not a missing value */
void study_cause(FILE *f, const char *c)
{
	tex_text(f, vv_study_is(c, "nan") ? "NaN" : c && c[0] ? c : "cause not given");
}

/* a name for gnuplot: quotes would end its string */
void study_gp_str(FILE *f, const char *name, int k, const char *s)
{
	fprintf(f, "%s%d = '", name, k);
	for (; *s; s++)
		fputc(*s == '\'' ? '_' : *s, f);
	fputs("'\n", f);
}

size_t study_len(struct json_object *a)
{
	return a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
}

struct json_object *study_at(struct json_object *a, size_t i)
{
	return i < study_len(a) ? json_object_array_get_idx(a, i) : NULL;
}

const struct vv_study_run *study_row(const struct study *s, struct json_object *o)
{
	if (!o || !json_object_is_type(o, json_type_int))
		return NULL;
	int64_t i = json_object_get_int64(o);
	return i >= 0 && (size_t)i < s->st.n ? &s->st.r[i] : NULL;
}


void study_remove_data(const struct study *s, const char *name)
{
	if (!s->c->data[0])
		return;
	char p[PATHLEN + 32];
	sfmt(p, sizeof p, "%s/%s", s->c->data, name);
	remove(p);
}
