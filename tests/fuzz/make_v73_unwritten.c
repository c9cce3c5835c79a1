// Writes a MATLAB v7.3 (HDF5) file whose variables t, x and y each declare 100,000,000 doubles
// in chunks that were never written: 2.5 KB on disk that HDF5 reads as 2.4 GB of fill values
// (12 GB and 47 s before the .mat memory rule of docs/formats.md). A fixture of issue 14.
//   build: HDF5_CC=gcc h5cc -o make_v73_unwritten make_v73_unwritten.c   (libhdf5-dev)
//   run:   ./make_v73_unwritten v73_unwritten_chunks_asks_12gb.mat
#include <hdf5.h>
#include <stdio.h>
#include <string.h>

static void add_variable(hid_t file, const char* name) {
  hsize_t dims[2] = {100000000, 1}; /* MATLAB's column-major dims, stored reversed */
  hsize_t chunk[2] = {1000000, 1};
  hid_t space = H5Screate_simple(2, dims, NULL);
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 2, chunk);
  H5Pset_deflate(plist, 3);
  hid_t set = H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  hid_t text = H5Tcopy(H5T_C_S1);
  H5Tset_size(text, 6);
  hid_t scalar = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(set, "MATLAB_class", text, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, text, "double");
  H5Aclose(attr);
  H5Sclose(scalar);
  H5Tclose(text);
  H5Dclose(set);
  H5Pclose(plist);
  H5Sclose(space);
}

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_userblock(fcpl, 512);
  hid_t file = H5Fcreate(argv[1], H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  add_variable(file, "t");
  add_variable(file, "x");
  add_variable(file, "y");
  H5Fclose(file);
  H5Pclose(fcpl);
  /* The 128-byte MAT-file header in the user block: text, subsystem offset, version 0x0200,
   * endian mark "IM". */
  char header[128];
  memset(header, ' ', 116);
  memcpy(header, "MATLAB 7.3 MAT-file, written by a SharkSim test fixture", 56);
  memset(header + 116, 0, 8);
  header[124] = 0x00;
  header[125] = 0x02;
  header[126] = 'I';
  header[127] = 'M';
  FILE* out = fopen(argv[1], "r+b");
  if (!out) return 1;
  fwrite(header, 1, sizeof header, out);
  fclose(out);
  return 0;
}
