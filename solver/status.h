/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Status codes and error messages: library functions return a status and fill a
   struct mpf_error; only main() decides to exit (house rule 7). */
#ifndef MPF_STATUS_H
#define MPF_STATUS_H

enum mpf_status {
	MPF_OK = 0,
	MPF_EINPUT,  /* bad case file, bad option, bad argument */
	MPF_ENOMEM,  /* allocation failed */
	MPF_ENOCONV, /* linear solver did not reach its tolerance */
	MPF_ENAN,    /* NaN or Inf in the state */
	MPF_EDOMAIN, /* a particle left the domain */
	MPF_EIO,     /* a file could not be written or read */
	MPF_EUNSUPPORTED
};

struct mpf_error {
	int code;
	char msg[1024];
};

/* Record the first error (later ones are dropped, so the root cause is kept)
   and return its code. */
int mpf_fail(struct mpf_error *e, int code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
const char *mpf_strerror(int code);

#endif
