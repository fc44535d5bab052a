// Whitespace-separated float64 parsing for the dump reader.
// std::from_chars gives correctly rounded doubles (GCC >= 12 implements the
// Eisel-Lemire/fast_float algorithm), several times faster than strtod.
// Loaded by postprocess/_fastparse.py through ctypes.

#include <charconv>
#include <cstddef>

extern "C" {

// Parse up to `want` numbers from buf[0, len). Returns how many were parsed
// and stores in *used the offset just past the last one. Stops early at the
// end of the buffer; returns -1 - k when the text at offset k is not a number.
long ga_parse_doubles(const char *buf, long len, double *out, long want, long *used)
{
  const char *p = buf, *end = buf + len;
  long n = 0;
  while (n < want) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
    if (p >= end) break;
    const char *start = p;
    if (*p == '+') ++p;    // from_chars rejects a leading '+'
    auto result = std::from_chars(p, end, out[n]);
    if (result.ec != std::errc() ||
        (result.ptr < end && *result.ptr != ' ' && *result.ptr != '\t' && *result.ptr != '\n' &&
         *result.ptr != '\r')) {
      *used = start - buf;
      return -1 - static_cast<long>(start - buf);
    }
    p = result.ptr;
    ++n;
  }
  *used = p - buf;
  return n;
}
}
