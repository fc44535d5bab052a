// Whitespace-separated float64 parsing for the dump reader.
// std::from_chars gives correctly rounded doubles (GCC >= 12 implements the
// Eisel-Lemire/fast_float algorithm), several times faster than strtod.
// Loaded by postprocess/_fastparse.py through ctypes.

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
