/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target for the case parser (make fuzz): arbitrary bytes as a
   case file. Properties checked on every input:
     - the parser returns (no crash, no hang: libFuzzer's -timeout), and an error has
       a message that names the file, and where it names a line and a key, a line
       and a key of the text (tests/fuzz.h);
     - a case that parses is written by case_write and parsed again to the same
       text (case_write is the provenance of every run, case.txt and the stamps).
   The text is parsed from memory under the name $CASE_FUZZ_ROOT/verify/fuzz.ini, a
   path that never exists: relative includes resolve into CASE_FUZZ_ROOT, where make
   fuzz puts copies of reference/ini files, never into the user's folders. The parser only
   reads files. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "fuzz.h"

static char name[4096];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	fuzz_name(name, sizeof name, "verify/fuzz.ini");
	return 0;
}

/* case_write into a fresh string (free it) */
static char *written(const struct case_params *c)
{
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);
	if (!m)
		abort();
	case_write(c, m);
	fclose(m);
	return text;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = fuzz_text(data, size);
	if (!text)
		return 0;
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	int st = case_load_string(&c, text, name, &err);
	if (st)
		fuzz_check_error(&err, name, text);
	free(text);
	if (st)
		return 0;
	char *once = written(&c);
	struct case_params c2;
	struct mpf_error err2 = { 0 };
	case_defaults(&c2);
	if (case_load_string(&c2, once, name, &err2)) {
		fprintf(stderr, "case_write output does not parse: %s\n--- text:\n%s", err2.msg, once);
		abort();
	}
	char *twice = written(&c2);
	if (strcmp(once, twice)) {
		fprintf(stderr, "case_write is not a fixed point\n--- first:\n%s--- second:\n%s", once, twice);
		abort();
	}
	free(once);
	free(twice);
	return 0;
}
