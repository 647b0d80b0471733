#include "scenario/samples_csv.hpp"

#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "core/read_file.hpp"
#include "core/text.hpp"

namespace wmr {

namespace {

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

}  // namespace

SamplesParams parse_samples_csv(std::string_view text, const std::string& display_name) {
  constexpr std::string_view kColumns[] = {"t", "x", "y"};
  SamplesParams samples;
  std::size_t line_number = 0;
  bool header_seen = false;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++line_number;
    line = trim(line);
    if (line.empty()) continue;
    if (line.find('\0') != std::string_view::npos) {
      fail(display_name, line_number, "", "binary data in a text file");
    }
    std::string_view cells[3];
    std::size_t count = 0;
    for (std::string_view rest = line;;) {
      const std::size_t comma = rest.find(',');
      if (count == 3) fail(display_name, line_number, "", "expected 3 columns (t,x,y), got more");
      cells[count++] = rest.substr(0, comma);
      if (comma == std::string_view::npos) break;
      rest = rest.substr(comma + 1);
    }
    if (!header_seen) {
      if (count != 3 || trim(cells[0]) != "t" || trim(cells[1]) != "x" || trim(cells[2]) != "y") {
        fail(display_name, line_number, "", "expected the header \"t,x,y\"");
      }
      header_seen = true;
      continue;
    }
    if (count != 3) {
      fail(display_name, line_number, "",
           "expected 3 columns (t,x,y), got " + std::to_string(count));
    }
    if (samples.t.size() == kMaxSampleRows) {
      fail(display_name, line_number, "",
           "too many rows (the limit is " + std::to_string(kMaxSampleRows) + ")");
    }
    const double t = parse_cell(cells[0], display_name, line_number, kColumns[0]);
    if (!samples.t.empty() && !(t > samples.t.back())) {
      fail(display_name, line_number, "t", "times must strictly increase");
    }
    samples.t.push_back(t);
    samples.x.push_back(parse_cell(cells[1], display_name, line_number, kColumns[1]));
    samples.y.push_back(parse_cell(cells[2], display_name, line_number, kColumns[2]));
  }
  if (!header_seen)
    throw InputError(shown(display_name, 200) + ": empty file, expected the header \"t,x,y\"");
  if (samples.t.size() < 2) {
    throw InputError(shown(display_name, 200) + ": needs at least two samples, got " +
                     std::to_string(samples.t.size()));
  }
  return samples;
}

SamplesParams read_samples_csv(const std::filesystem::path& file) {
  return parse_samples_csv(read_text_file(file, kMaxSampleBytes), file.string());
}

}  // namespace wmr
