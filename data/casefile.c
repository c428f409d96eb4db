/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Case files and the case.txt of a run folder, through the solver's one case parser
   (solver/case.c on libinih): the parsed parameters, and the text of each key the file
   gives as case_write renders it (so that "1.0e-10" and "1e-10" read the same). */
#include <stdlib.h>
#include <string.h>

#include "data.h"

int data_case_read(const char *path, struct data_case *dc, struct mpf_error *err)
{
	memset(dc, 0, sizeof *dc);
	case_defaults(&dc->c);
	int st = case_parse(&dc->c, path, err);
	if (st)
		return st;
	char *text = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&text, &len);
	if (!f)
		return mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
	case_write(&dc->c, f);
	fclose(f);
	char *save = NULL;
	for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
		char *eq = strstr(line, " = ");
		if (!eq || dc->n == DATA_CASE_KEYS)
			continue;
		*eq = 0;
		if (!case_given(&dc->c, line) || data_case_get(dc, line))
			continue; /* a default, or the second shape of a repeated key */
		snprintf(dc->key[dc->n], sizeof dc->key[0], "%s", line);
		snprintf(dc->val[dc->n], sizeof dc->val[0], "%s", eq + 3);
		dc->n++;
	}
	free(text);
	return MPF_OK;
}

const char *data_case_get(const struct data_case *dc, const char *key)
{
	for (int i = 0; i < dc->n; i++)
		if (strcmp(dc->key[i], key) == 0)
			return dc->val[i];
	return NULL;
}
