// One core's memory bandwidth (STREAM's copy, scale, add and triad over arrays far larger than
// the caches) and its double-precision arithmetic rate (independent multiply-adds on SSE2
// 2-wide vectors, the default x86-64 target the package is built for), best of several
// repeats, in CPU time (on a shared machine the wall time counts the waits too): the limits
// the bench/README.md figures are compared with.
//   c++ -O3 -o stream bench/stream.cpp && ./stream [million doubles per array, default 32]
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>
#include <algorithm>

static double now()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv)
{
  const size_t n = (argc > 1 ? std::atol(argv[1]) : 32) * 1000000;
  std::vector<double> a(n, 1.0), b(n, 2.0), c(n, 0.0);
  const double s = 3.0;
  const int repeat = 10;
  double best[4] = {1e30, 1e30, 1e30, 1e30};
  for (int r = 0; r < repeat; r++) {
    double t = now();
    for (size_t i = 0; i < n; i++) c[i] = a[i];
    best[0] = std::min(best[0], now() - t);
    t = now();
    for (size_t i = 0; i < n; i++) b[i] = s * c[i];
    best[1] = std::min(best[1], now() - t);
    t = now();
    for (size_t i = 0; i < n; i++) c[i] = a[i] + b[i];
    best[2] = std::min(best[2], now() - t);
    t = now();
    for (size_t i = 0; i < n; i++) a[i] = b[i] + s * c[i];
    best[3] = std::min(best[3], now() - t);
  }
  const char *name[4] = {"copy", "scale", "add", "triad"};
  const double bytes[4] = {16.0, 16.0, 24.0, 24.0};
  for (int k = 0; k < 4; k++)
    std::printf("%-6s %8.2f GB/s\n", name[k], bytes[k] * n / best[k] * 1e-9);

  // arithmetic: 14 independent chains of 2-wide vectors (SSE2, the default x86-64 target)
  // x = x * m + d, 4 flops per chain and step, kept in registers
  typedef double v2d __attribute__((vector_size(16)));
  const int chains = 14;
  const long iters = 50000000;
  volatile double mv = 0.999999999, dv = 1e-9;    // not known to the compiler
  const v2d m = {mv, mv}, d = {dv, dv};
  v2d x[chains];
  for (int k = 0; k < chains; k++) x[k] = v2d{1.0, 1.0 + 1e-9 * k};
  double tbest = 1e30;
  for (int r = 0; r < 5; r++) {
    const double t = now();
    for (long it = 0; it < iters; it++)
      for (int k = 0; k < chains; k++) {
        x[k] = x[k] * m + d;
        asm volatile("" : "+x"(x[k]));    // no closed form, no skipped steps
      }
    tbest = std::min(tbest, now() - t);
  }
  double sum = 0.0;
  for (int k = 0; k < chains; k++) sum += x[k][0] + x[k][1];
  std::printf("mul+add %8.2f Gflop/s (checksum %.6f)\n", 4.0 * chains * iters / tbest * 1e-9, sum);
  return 0;
}
