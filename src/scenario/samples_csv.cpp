#include "scenario/samples_csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"

namespace wmr {

namespace {

constexpr const char* kHeaderExpected =
    "expected a header naming the columns x and y (or x_m, y_m), and t unless "
    "trajectory.speed is given, e.g. \"t,x,y\"";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

[[noreturn]] void fail(const std::string& file, std::size_t line, std::string_view column,
                       const std::string& problem) {
  std::string message = shown(file, 200) + ":" + std::to_string(line) + ": ";
  if (!column.empty()) message += std::string(column) + ": ";
  throw InputError(message + problem);
}

double parse_cell(std::string_view cell, const std::string& file, std::size_t line,
                  std::string_view column) {
  cell = trim(cell);
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error == std::errc::result_out_of_range) {
    fail(file, line, column, "number out of range: \"" + shown(cell) + "\"");
  }
  if (error != std::errc() || end != cell.data() + cell.size() || cell.empty()) {
    fail(file, line, column, "expected a number, got \"" + shown(cell) + "\"");
  }
  if (!std::isfinite(value)) {
    fail(file, line, column, "expected a finite number, got \"" + shown(cell) + "\"");
  }
  return value;
}

// The columns a header names, by their index in each row.
struct Columns {
  std::optional<std::size_t> t, x, y;
  std::size_t count = 0;
};

// Whether a header cell is a column name (a letter or _, then letters, digits, _, spaces or
// brackets), not a number: what tells a header from a row.
bool is_name(std::string_view cell) {
  if (cell.empty() ||
      !(std::isalpha(static_cast<unsigned char>(cell.front())) != 0 || cell.front() == '_')) {
    return false;
  }
  return std::all_of(cell.begin(), cell.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == ' ' || c == '[' ||
           c == ']';
  });
}

// Splits a line at its commas into at most `limit` trimmed cells; returns how many the line
// has, up to limit + 1 (one more means "more than the limit").
std::size_t split_cells(std::string_view line, std::vector<std::string_view>& cells,
                        std::size_t limit) {
  cells.clear();
  for (std::string_view rest = line;;) {
    const std::size_t comma = rest.find(',');
    if (cells.size() == limit) return limit + 1;
    cells.push_back(trim(rest.substr(0, comma)));
    if (comma == std::string_view::npos) return cells.size();
    rest = rest.substr(comma + 1);
  }
}

// The columns of a header line (its '#' already removed), or nothing when it names no x and y:
// `t`, `t_s` or `time`, `x` or `x_m`, `y` or `y_m`, in any order; other columns are read past.
std::optional<Columns> header_columns(std::string_view line, const std::string& file,
                                      std::size_t line_number) {
  std::vector<std::string_view> cells;
  if (split_cells(line, cells, kMaxSampleColumns) > kMaxSampleColumns) {
    fail(file, line_number, "", "more than " + std::to_string(kMaxSampleColumns) + " columns");
  }
  if (!std::all_of(cells.begin(), cells.end(), is_name)) return std::nullopt;
  Columns columns;
  columns.count = cells.size();
  const auto claim = [&](std::optional<std::size_t>& column, std::size_t index) {
    if (column) {
      fail(file, line_number, cells[index],
           "names the column of \"" + shown(cells[*column]) + "\" again");
    }
    column = index;
  };
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] == "t" || cells[i] == "t_s" || cells[i] == "time") claim(columns.t, i);
    if (cells[i] == "x" || cells[i] == "x_m") claim(columns.x, i);
    if (cells[i] == "y" || cells[i] == "y_m") claim(columns.y, i);
  }
  if (!columns.x || !columns.y) return std::nullopt;
  return columns;
}

// The columns of the line before any header, or nothing for a comment that is no header. A
// header may stand in a comment (`# x_m,y_m,...`, as track databases write it); any other
// comment before it is read past. The header must fit `timing`.
std::optional<Columns> header_line(std::string_view line, bool comment, const PathTiming& timing,
                                   const std::string& file, std::size_t line_number) {
  const std::optional<Columns> columns =
      header_columns(comment ? trim(line.substr(1)) : line, file, line_number);
  if (!columns) {
    if (!comment) fail(file, line_number, "", kHeaderExpected);
    return columns;
  }
  if (!columns->t && !timing.speed) {
    fail(file, line_number, "",
         "no t column: give trajectory.speed to drive the points at a constant speed");
  }
  if (columns->t && timing.speed) {
    fail(file, line_number, "",
         "has a t column, so trajectory.speed (for files of points without times) "
         "does not apply");
  }
  return columns;
}

// Appends a point of a path driven at `speed` [m/s], timed by the arc length from the point
// before it (the first at t = 0); `line` names it in an error.
void append_point(SamplesParams& samples, double x, double y, double speed, const std::string& file,
                  std::size_t line) {
  double t = 0.0;
  if (!samples.x.empty()) {
    t = samples.t.back() + std::hypot(x - samples.x.back(), y - samples.y.back()) / speed;
    if (!(t > samples.t.back())) {
      fail(file, line, "",
           "repeats the point before it (a path of points needs distinct "
           "neighbours to be timed by its length)");
    }
  }
  samples.t.push_back(t);
  samples.x.push_back(x);
  samples.y.push_back(y);
}

}  // namespace

SamplesParams parse_samples_csv(std::string_view text, const std::string& display_name,
                                const PathTiming& timing) {
  SamplesParams samples;
  std::optional<Columns> columns;
  std::size_t last_row = 0;  // the file's line of the last sample
  std::vector<std::string_view> cells;
  std::size_t line_number = 0;
  bool any_line = false;  // a line that is not blank
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++line_number;
    line = trim(line);
    if (line.empty()) continue;
    any_line = true;
    if (line.find('\0') != std::string_view::npos) {
      fail(display_name, line_number, "", "binary data in a text file");
    }
    const bool comment = line.front() == '#';
    if (!columns) {
      columns = header_line(line, comment, timing, display_name, line_number);
      continue;
    }
    if (comment) continue;
    const std::size_t count = split_cells(line, cells, columns->count);
    if (count != columns->count) {
      fail(display_name, line_number, "",
           "expected " + std::to_string(columns->count) + " columns, as the header names, got " +
               (count > columns->count ? std::string("more") : std::to_string(count)));
    }
    if (samples.x.size() == kMaxSampleRows) {
      fail(display_name, line_number, "",
           "too many rows (the limit is " + std::to_string(kMaxSampleRows) + ")");
    }
    last_row = line_number;
    if (!columns->t) {
      append_point(samples, parse_cell(cells[*columns->x], display_name, line_number, "x"),
                   parse_cell(cells[*columns->y], display_name, line_number, "y"), *timing.speed,
                   display_name, line_number);
      continue;
    }
    const double t = parse_cell(cells[*columns->t], display_name, line_number, "t");
    if (!samples.t.empty() && !(t > samples.t.back())) {
      fail(display_name, line_number, "t", "times must strictly increase");
    }
    samples.t.push_back(t);
    samples.x.push_back(parse_cell(cells[*columns->x], display_name, line_number, "x"));
    samples.y.push_back(parse_cell(cells[*columns->y], display_name, line_number, "y"));
  }
  if (!columns) {
    throw InputError(shown(display_name, 200) + (any_line ? ": no header: " : ": empty file, ") +
                     kHeaderExpected);
  }
  if (timing.closed && columns->t) {
    throw InputError(shown(display_name, 200) +
                     ": trajectory.closed needs a file without a t column (times close no "
                     "loop)");
  }
  if (timing.closed && !samples.x.empty() &&
      (samples.x.back() != samples.x.front() || samples.y.back() != samples.y.front())) {
    append_point(samples, samples.x.front(), samples.y.front(), *timing.speed, display_name,
                 last_row);
  }
  if (samples.x.size() < 2) {
    throw InputError(shown(display_name, 200) + ": needs at least two samples, got " +
                     std::to_string(samples.x.size()));
  }
  return samples;
}

SamplesParams read_samples_csv(const std::filesystem::path& file, const PathTiming& timing) {
  return parse_samples_csv(read_text_file(file, kMaxSampleBytes), file.string(), timing);
}

}  // namespace wmr
