/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The key table (case_keys.c) as the case reader (case.c) uses it; internal to the
   case files. */
#ifndef MPF_CASE_KEYS_H
#define MPF_CASE_KEYS_H

#include "case.h"

/* the length of a refused value's reason, with its terminator */
#define CASE_KEY_MSG 400

/* Set the key `name` of c from its text `value`, checked against the key's type and
   range, and mark it given: 1. Refused (an unknown key, a value of the wrong kind, out
   of range, too long, too many shapes): 0, and why in msg, without the key's name.
   cleared: NULL for a file's keys; for the --set overrides, one flag a key (as many as
   c->given), set when the first --set of a shape key has replaced the file's list. */
int case_key_set(struct case_params *c, const char *name, const char *value, unsigned char *cleared,
		 char msg[CASE_KEY_MSG]);

#endif
