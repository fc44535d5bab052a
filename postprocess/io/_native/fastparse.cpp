// Whitespace-separated float64 parsing for the dump reader.
// std::from_chars gives correctly rounded doubles (GCC >= 12 implements the
// Eisel-Lemire/fast_float algorithm), several times faster than strtod.
// Loaded by postprocess/_fastparse.py through ctypes.

#include <algorithm>
#include <charconv>
#include <cstddef>

namespace {
inline bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
}    // namespace

extern "C" {

// Parse up to `want` numbers from buf[0, len) into a column-major table of
// `ncols` columns and `nrows` rows, starting at flat (row-major) value index
// `first`: value v goes to out[(v % ncols) * nrows + v / ncols]. With
// ncols = 1 this is a plain array. Returns how many were parsed and stores in
// *used the offset just past the last one (and the whitespace after it).
// Stops early at the end of the buffer; returns -1 - k when the text at
// offset k is not a number.
long ga_parse_table(const char *buf, long len, double *out, long want, long first, long nrows,
                    long ncols, long *used)
{
  const char *p = buf, *end = buf + len;
  long row = first / ncols, col = first % ncols;
  long n = 0;
  while (n < want) {
    while (p < end && is_space(*p)) ++p;
    if (p >= end) break;
    const char *start = p;
    if (*p == '+') ++p;    // from_chars rejects a leading '+'
    double value;
    auto result = std::from_chars(p, end, value);
    if (result.ec != std::errc() || (result.ptr < end && !is_space(*result.ptr))) {
      *used = start - buf;
      return -1 - static_cast<long>(start - buf);
    }
    out[col * nrows + row] = value;
    if (++col == ncols) {
      col = 0;
      ++row;
    }
    p = result.ptr;
    ++n;
  }
  *used = p - buf;
  return n;
}
}

#include <cstring>
#include <thread>

extern "C" {

// The same table parse split over `nthreads` threads at line boundaries, for
// a block of `nrows` lines of `ncols` numbers each (a dump frame: one atom
// per line). Returns nrows * ncols with *used past the last line's number,
// or -2 when the buffer does not hold all the lines or a part does not parse
// to its share (the caller then uses the single-thread parse, which names
// the fault exactly).
long ga_parse_lines_mt(const char *buf, long len, double *out, long nrows, long ncols,
                       int nthreads, long *used)
{
  if (nthreads < 1) nthreads = 1;
  // line starts of each thread's first row, and the end of the last row
  long *starts = new long[nthreads + 1];
  long rows_per = (nrows + nthreads - 1) / nthreads;
  long pos = 0, row = 0;
  int part = 0;
  starts[0] = 0;
  while (row < nrows) {
    const char *nl = static_cast<const char *>(memchr(buf + pos, '\n', len - pos));
    if (!nl) {
      // the last row may end at the end of the buffer without a newline
      if (row == nrows - 1) {
        pos = len;
        ++row;
        break;
      }
      delete[] starts;
      return -2;
    }
    pos = (nl - buf) + 1;
    ++row;
    if (row % rows_per == 0 && row < nrows) starts[++part] = pos;
  }
  const int parts = part + 1;
  starts[parts] = pos;
  long *counts = new long[parts];
  long *ends = new long[parts];
  auto work = [&](int p) {
    const long first_row = p * rows_per;
    const long want = (std::min(nrows, first_row + rows_per) - first_row) * ncols;
    counts[p] = ga_parse_table(buf + starts[p], starts[p + 1] - starts[p], out, want,
                               first_row * ncols, nrows, ncols, &ends[p]);
    if (counts[p] != want) counts[p] = -1;
  };
  std::thread *threads = new std::thread[parts > 1 ? parts - 1 : 1];
  for (int p = 1; p < parts; p++) threads[p - 1] = std::thread(work, p);
  work(0);
  for (int p = 1; p < parts; p++) threads[p - 1].join();
  long total = 0;
  bool ok = true;
  for (int p = 0; p < parts; p++) {
    if (counts[p] < 0) ok = false;
    else total += counts[p];
  }
  *used = starts[parts - 1] + ends[parts - 1];
  delete[] threads;
  delete[] counts;
  delete[] ends;
  delete[] starts;
  return ok && total == nrows * ncols ? total : -2;
}
}
