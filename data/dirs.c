/* Output folders. */
#include <errno.h>
#include <string.h>

#include "data.h"
#include "output.h"

int data_mkdirs(const char *path, struct mpf_error *err)
{
	if (output_mkdirs(path))
		return mpf_fail(err, MPF_EIO, "%s: cannot create: %s", path, strerror(errno));
	return MPF_OK;
}
