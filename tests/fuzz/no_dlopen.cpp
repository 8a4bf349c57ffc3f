// The fuzz targets must never load a library: the inputs that could make the
// scenario loader open one are skipped, and this definition, which takes the
// place of the C library's for the whole process, makes any that slips through
// a finding instead of a load. (No header here declares dlopen.)
#include <cstdio>
#include <cstdlib>

extern "C" void* dlopen(const char* file, int) {
  std::fprintf(stderr, "fuzz: refusing to load a library: %s\n", file ? file : "(null)");
  std::abort();
}
