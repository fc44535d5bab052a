// Row-checked parsing of a LAMMPS text dump frame, for postprocess/io/dump_text.py.
//
// A frame is `nrows` lines of `ncols` whitespace-separated values. Each row
// is checked on its own: it must hold exactly `ncols` values, each a number
// unless its column is marked as text (then the value is skipped here and
// read by the caller). The frame is split between threads at line
// boundaries; each thread counts its own lines, then parses and checks its
// rows, so a fault is found wherever it lies and the first faulty row is the
// one reported, whatever the thread count.
//
// std::from_chars gives correctly rounded doubles (GCC >= 12 implements the
// Eisel-Lemire/fast_float algorithm), several times faster than strtod.
// Loaded through ctypes by postprocess/io/fastparse.py.

#include <algorithm>
#include <charconv>
#include <cstring>
#include <thread>
#include <vector>

namespace {

// what a caller learns about the first faulty row
enum Fault : long { FAULT_NONE = 0, FAULT_NOT_A_NUMBER = 1, FAULT_TOO_FEW = 2, FAULT_TOO_MANY = 3 };

struct RowFault {
  long kind = FAULT_NONE;
  long row = 0;       // row index within the frame
  long column = 0;    // column of the value at fault (ncols for a surplus value)
  long offset = 0;    // byte offset of the value at fault (the row's start for too few)
};

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The offset just past the n-th newline of buf[0, len), or -1 when there are
// fewer; *found counts the newlines seen. Counts in blocks (std::count
// vectorises) and finds the exact end with memchr only in the last block.
long nth_line_end(const char *buf, long len, long n, long *found)
{
  constexpr long BLOCK = 1 << 16;
  long pos = 0, seen = 0;
  while (pos < len) {
    const long stop = std::min(len, pos + BLOCK);
    const long here = std::count(buf + pos, buf + stop, '\n');
    if (seen + here >= n) break;
    seen += here;
    pos = stop;
  }
  while (seen < n && pos < len) {
    const char *nl = static_cast<const char *>(memchr(buf + pos, '\n', len - pos));
    if (!nl) break;
    pos = (nl - buf) + 1;
    ++seen;
  }
  *found = seen;
  return seen == n ? pos : -1;
}

// Parse the rows of buf[begin, end), which starts at a line start and holds
// whole lines (the last may lack its newline), into the column-major table
// out[col * nrows + row], rows numbered from first_row. Stops at the first
// faulty row.
void parse_rows(const char *buf, long begin, long end, long first_row, long nrows, long ncols,
                const unsigned char *text, double *out, RowFault *fault)
{
  const char *p = buf + begin, *stop = buf + end;
  for (long row = first_row; p < stop; ++row) {
    const char *line = p;
    for (long col = 0; col < ncols; ++col) {
      while (p < stop && is_blank(*p)) ++p;
      if (p >= stop || *p == '\n') {
        *fault = {FAULT_TOO_FEW, row, col, line - buf};
        return;
      }
      const char *start = p;
      if (text[col]) {
        while (p < stop && !is_blank(*p) && *p != '\n') ++p;
        continue;
      }
      if (*p == '+') ++p;    // from_chars rejects a leading '+'
      double value;
      auto result = std::from_chars(p, stop, value);
      if (result.ec != std::errc() ||
          (result.ptr < stop && !is_blank(*result.ptr) && *result.ptr != '\n')) {
        *fault = {FAULT_NOT_A_NUMBER, row, col, start - buf};
        return;
      }
      out[col * nrows + row] = value;
      p = result.ptr;
    }
    while (p < stop && is_blank(*p)) ++p;
    if (p < stop && *p != '\n') {
      *fault = {FAULT_TOO_MANY, row, ncols, p - buf};
      return;
    }
    if (p < stop) ++p;    // the newline
  }
}

}    // namespace

extern "C" {

// Parse one frame of `nrows` rows from buf[0, len) on `nthreads` threads.
// `text[c]` != 0 marks column c as text (skipped). `at_eof` says that buf
// ends where the file ends, so a last row without a newline is complete.
// Returns:
//   0   parsed; *used is the offset just past the frame's last line;
//   -1  a faulty row: fault[0..3] = kind, row, column, byte offset;
//   -2  the buffer holds fewer than nrows lines; fault[1] = lines found.
long ga_parse_frame(const char *buf, long len, int at_eof, double *out, long nrows, long ncols,
                    const unsigned char *text, int nthreads, long min_part_bytes, long *used,
                    long *fault_out)
{
  long found = 0;
  long end = nrows ? nth_line_end(buf, len, nrows, &found) : 0;
  if (end < 0) {
    // a last row without its newline, at the end of the file
    const bool last_unterminated = at_eof && found == nrows - 1 && len > 0 && buf[len - 1] != '\n';
    if (!last_unterminated) {
      fault_out[0] = 0;
      fault_out[1] = found;
      return -2;
    }
    end = len;
  }
  *used = end;
  if (nrows == 0) return 0;

  // split at line starts into parts of about equal bytes, none under
  // min_part_bytes (a thread's start costs more than parsing a small frame)
  const long most = end / std::max(1L, min_part_bytes);
  int parts = static_cast<int>(std::max(1L, std::min<long>(nthreads, most)));
  std::vector<long> starts(parts + 1, end);
  starts[0] = 0;
  for (int k = 1; k < parts; ++k) {
    long at = std::max(starts[k - 1], end * k / parts);
    const char *nl = at < end ? static_cast<const char *>(memchr(buf + at, '\n', end - at)) : nullptr;
    starts[k] = nl ? (nl - buf) + 1 : end;
  }
  std::vector<long> lines(parts, 0);
  std::vector<RowFault> faults(parts);
  auto count = [&](int k) { lines[k] = std::count(buf + starts[k], buf + starts[k + 1], '\n'); };
  auto parse = [&](int k, long first_row) {
    parse_rows(buf, starts[k], starts[k + 1], first_row, nrows, ncols, text, out, &faults[k]);
  };
  std::vector<long> first_rows(parts, 0);
  if (parts == 1) {
    parse(0, 0);
  } else {
    // a part's first row needs the lines of the parts before it, not its own
    std::vector<std::thread> pool;
    for (int k = 1; k < parts - 1; ++k) pool.emplace_back(count, k);
    count(0);
    for (auto &t : pool) t.join();
    pool.clear();
    for (int k = 1; k < parts; ++k) first_rows[k] = first_rows[k - 1] + lines[k - 1];
    for (int k = 1; k < parts; ++k) pool.emplace_back(parse, k, first_rows[k]);
    parse(0, 0);
    for (auto &t : pool) t.join();
  }
  for (int k = 0; k < parts; ++k) {    // parts run in row order: the first fault is the first row's
    if (faults[k].kind != FAULT_NONE) {
      fault_out[0] = faults[k].kind;
      fault_out[1] = faults[k].row;
      fault_out[2] = faults[k].column;
      fault_out[3] = faults[k].offset;
      return -1;
    }
  }
  return 0;
}
}
