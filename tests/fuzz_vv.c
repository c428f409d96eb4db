/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target for the harness's readers of ini text (make fuzz): arbitrary bytes
   as a benchmark's case file, its [verify] section read for the full and the CI subset
   (vv_case_load_text, verify/vv_case.c), and as the gate's reference files, gate.ini
   with its fixed keys and paper.ini with any (vv_table_load_text, verify/vv_table.c).
   Properties checked on every input:
     - each reader returns (no crash, no hang: libFuzzer's -timeout), and an error has a
       message that names the file, and where it names a line and a key, a line and a
       key of the text (tests/fuzz.h);
     - a table that reads finds each of its entries again by section and key.
   The texts are parsed from memory under names in $CASE_FUZZ_ROOT, as fuzz_case.c's. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "vv.h"

static char case_name[4096], gate_name[4096], paper_name[4096];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc;
	(void)argv;
	fuzz_name(case_name, sizeof case_name, "verify/fuzz.ini");
	fuzz_name(gate_name, sizeof gate_name, "reference/gate.ini");
	fuzz_name(paper_name, sizeof paper_name, "reference/paper.ini");
	return 0;
}

/* The methods' judges (the registry of verify/vv_bench.c names them), which reading a
   case only looks up by name: never called here */
#define JUDGE_NEVER_CALLED(judge)                                                                                    \
	int judge(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b, \
		  struct vv_checks *ck, struct mpf_error *err)                                                       \
	{                                                                                                            \
		(void)vc, (void)runs, (void)nruns, (void)datadir, (void)b, (void)ck, (void)err;                      \
		abort();                                                                                             \
	}
JUDGE_NEVER_CALLED(vv_judge_oscillation)
JUDGE_NEVER_CALLED(vv_judge_laplace)
JUDGE_NEVER_CALLED(vv_judge_menisci)
JUDGE_NEVER_CALLED(vv_judge_film)

static void read_table(const char *text, const char *name)
{
	static struct vv_table t;
	struct mpf_error err = { 0 };
	if (vv_table_load_text(&t, text, name, &err)) {
		fuzz_check_error(&err, name, text);
		return;
	}
	for (int i = 0; i < t.n; i++)
		if (!vv_table_get(&t, t.sec[i], t.key[i]))
			fuzz_fail("an entry of the table is not found again", t.key[i], text);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = fuzz_text(data, size);
	if (!text)
		return 0;
	static struct vv_case vc;
	const char *subsets[] = { "full", "ci" };
	for (int s = 0; s < 2; s++) {
		struct mpf_error err = { 0 };
		if (vv_case_load_text(&vc, text, case_name, subsets[s], &err))
			fuzz_check_error(&err, case_name, text);
	}
	read_table(text, gate_name);
	read_table(text, paper_name);
	free(text);
	return 0;
}
