/* Small helpers for writing HDF5 datasets with a "units" attribute. */
#ifndef BFB_H5OUT_H
#define BFB_H5OUT_H

#include <hdf5.h>

hid_t h5o_group(hid_t parent, const char *name);
int h5o_attr_str(hid_t obj, const char *name, const char *value);
int h5o_attr_double(hid_t obj, const char *name, double v);
/* rows x cols doubles (cols 1: 1-D). */
int h5o_double(hid_t g, const char *name, const double *v, long rows, int cols, const char *units);
int h5o_long(hid_t g, const char *name, const long *v, long rows, const char *units);
int h5o_int(hid_t g, const char *name, const int *v, long rows, const char *units);

#endif
