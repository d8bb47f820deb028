#include "h5out.h"

#include <string.h>

hid_t h5o_group(hid_t parent, const char *name)
{
    return H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
}

int h5o_attr_str(hid_t obj, const char *name, const char *value)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, strlen(value) + 1);
    H5Tset_strpad(t, H5T_STR_NULLTERM);
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    int r = (a >= 0 && H5Awrite(a, t, value) >= 0) ? 0 : -1;
    if (a >= 0) H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
    return r;
}

int h5o_attr_double(hid_t obj, const char *name, double v)
{
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT);
    int r = (a >= 0 && H5Awrite(a, H5T_NATIVE_DOUBLE, &v) >= 0) ? 0 : -1;
    if (a >= 0) H5Aclose(a);
    H5Sclose(sp);
    return r;
}

static int write(hid_t g, const char *name, hid_t ftype, hid_t mtype, const void *v, long rows, int cols,
                 const char *units)
{
    hsize_t dims[2] = {(hsize_t)rows, (hsize_t)cols};
    hid_t sp = H5Screate_simple(cols > 1 ? 2 : 1, dims, NULL);
    hid_t d = H5Dcreate2(g, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int r = d >= 0 ? 0 : -1;
    if (r == 0 && rows > 0 && H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) r = -1;
    if (r == 0 && units) r = h5o_attr_str(d, "units", units);
    if (d >= 0) H5Dclose(d);
    H5Sclose(sp);
    return r;
}

int h5o_double(hid_t g, const char *name, const double *v, long rows, int cols, const char *units)
{
    return write(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v, rows, cols, units);
}

int h5o_long(hid_t g, const char *name, const long *v, long rows, const char *units)
{
    return write(g, name, H5T_STD_I64LE, H5T_NATIVE_LONG, v, rows, 1, units);
}

int h5o_int(hid_t g, const char *name, const int *v, long rows, const char *units)
{
    return write(g, name, H5T_STD_I32LE, H5T_NATIVE_INT, v, rows, 1, units);
}
