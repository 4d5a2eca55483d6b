/* writeForeignHdf5: valid HDF5 files that are not sphSuite checkpoints, for the bad-input tests
 * (a restart must refuse them by name, saying what is missing).
 * Usage: writeForeignHdf5 FILE [plain|formatOnly]
 *   plain       another program's output: /fields/temperature (4 doubles), attribute 'creator'
 *   formatOnly  the checkpoint's 'format' attribute and nothing else (no version, no particles)
 */
#include <hdf5.h>

#include <stdio.h>
#include <string.h>

static int stringAttribute(hid_t where, const char* name, const char* value)
{
    hid_t type = H5Tcopy(H5T_C_S1), space = H5Screate(H5S_SCALAR);
    H5Tset_size(type, strlen(value));
    hid_t a = H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const int ok = a >= 0 && H5Awrite(a, type, value) >= 0;
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    return ok;
}

int main(int argc, char** argv)
{
    if (argc < 2 || argc > 3 || (argc == 3 && strcmp(argv[2], "plain") != 0 && strcmp(argv[2], "formatOnly") != 0))
    {
        fprintf(stderr, "Usage: %s FILE [plain|formatOnly]\n", argv[0]);
        return 1;
    }
    const int formatOnly = argc == 3 && strcmp(argv[2], "formatOnly") == 0;
    hid_t f = H5Fcreate(argv[1], H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) return 1;
    int ok;
    if (formatOnly) ok = stringAttribute(f, "format", "sphSuite checkpoint");
    else
    {
        ok = stringAttribute(f, "creator", "writeForeignHdf5 (sphSuite bad-input test)");
        const hsize_t n = 4;
        const double values[4] = {293.15, 294.0, 295.5, 297.25};
        hid_t g = H5Gcreate2(f, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        hid_t space = H5Screate_simple(1, &n, NULL);
        hid_t d = H5Dcreate2(g, "temperature", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        ok = ok && g >= 0 && d >= 0 && H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) >= 0;
        H5Dclose(d);
        H5Sclose(space);
        H5Gclose(g);
    }
    return H5Fclose(f) >= 0 && ok ? 0 : 1;
}
