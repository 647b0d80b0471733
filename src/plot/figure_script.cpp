#include "plot/figure_script.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string_view>
#include <utility>

#include "core/bytes.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "output/output_dir.hpp"
#include "plot/gnuplot.hpp"

namespace wmr {

namespace {

// The formats' names, in the order they are drawn.
std::vector<std::string> format_names(const PlotFormats& formats) {
  std::vector<std::string> names;
  if (formats.png) names.emplace_back("png");
  if (formats.pdf) names.emplace_back("pdf");
  if (formats.svg) names.emplace_back("svg");
  return names;
}

// Removes those of `figures` in `dir` that are not whole; returns the first, with why.
std::optional<std::pair<std::string, std::string>> remove_broken_figures(
    const std::filesystem::path& dir, const std::vector<std::string>& figures) {
  std::optional<std::pair<std::string, std::string>> first;
  for (const std::string& figure : figures) {
    std::string problem = figure_file_problem(dir / figure);
    if (problem.empty()) continue;
    std::error_code ec;
    std::filesystem::remove(dir / figure, ec);
    if (!first) first.emplace(figure, std::move(problem));
  }
  return first;
}

}  // namespace

void FigureScript::output(const std::string& figure) {
  figures_.push_back(figure);
  text_ << "set output " << gnuplot_quote(figure + ".") << ".figure_format\n";
}

std::string FigureScript::text() const {
  std::string formats;
  for (const std::string& name : format_names(formats_)) {
    formats += (formats.empty() ? "" : " ") + name;
  }
  const double width_cm = formats_.page_width ? kPageWidthCm : kColumnWidthCm;
  std::ostringstream gp;
  gp << "# Every figure is drawn once in each of `formats`: png for the screen at the sizes\n"
        "# in pixels given below; pdf and svg for print, print_width_cm wide, in the same\n"
        "# proportions.\n"
     << "formats = " << gnuplot_quote(formats) << "\n"
     << "print_width_cm = " << format_number(width_cm) << "\n"
     << "print_font = " << (formats_.page_width ? 9 : 7) << "\n"
     << "print_height_cm(w, h) = print_width_cm * h / w\n"
     << "svg_px(cm) = int(cm / 2.54 * 96 + 0.5)\n"
     << "terminal(w, h) = figure_format eq 'png' ? sprintf(\"set terminal pngcairo enhanced "
        "size %d,%d font 'Sans,10'\", w, h) : figure_format eq 'pdf' ? sprintf(\"set terminal "
        "pdfcairo enhanced size %.3fcm,%.3fcm font 'Sans,%d'\", print_width_cm, "
        "print_height_cm(w, h), print_font) : sprintf(\"set terminal svg enhanced size %d,%d "
        "dynamic font 'Sans,%d' background '#ffffff'\", svg_px(print_width_cm), "
        "svg_px(print_height_cm(w, h)), print_font)\n"
     << "do for [figure_format in formats] {\n"
     << text_.str() << "set output\n}\n";
  return gp.str();
}

std::vector<std::string> FigureScript::files() const {
  std::vector<std::string> out;
  for (const std::string& name : format_names(formats_)) {
    for (const std::string& figure : figures_) {
      std::string file = figure;
      file.append(".").append(name);
      out.push_back(std::move(file));
    }
  }
  return out;
}

std::string run_figure_script(const std::filesystem::path& dir, const std::string& script_name,
                              const FigureScript& script, const StopToken& stop) {
  if (!find_program("gnuplot")) return "gnuplot is not installed; no plots";
  const std::string log_name = script_name + ".log";
  std::error_code ec;
  int status = -1;
  try {
    write_file(dir / script_name, script.text());
    status = run_program({"gnuplot", script_name}, dir, dir / log_name, stop);
  } catch (const ExternalFailure& e) {
    // No room for the script, or for gnuplot's log: plots never fail a run.
    const std::string full = full_disk_note(dir);
    return e.what() + (full.empty() ? "" : "; " + full) + "; no plots";
  }
  // Ctrl-C reaches gnuplot too; its death is then the interrupt, not a plotting failure. An
  // interrupted sweep keeps its folder: without a figure cut short, or the log of the kill.
  if (stop.stop_requested()) {
    remove_broken_figures(dir, script.files());
    std::filesystem::remove(dir / log_name, ec);
    stop.throw_if_stopped();
  }
  // Before the broken figures are removed, which frees their room.
  const std::string full = full_disk_note(dir);
  const auto broken = remove_broken_figures(dir, script.files());
  if (status == 0 && !broken) {
    std::filesystem::remove(dir / log_name, ec);
    return "";
  }
  // An empty log (gnuplot said nothing, or had no room to say it) is no help to point at.
  std::string why;
  if (std::filesystem::file_size(dir / log_name, ec) > 0 && !ec) {
    why = "see " + log_name + " in the output folder";
  } else {
    std::filesystem::remove(dir / log_name, ec);
  }
  if (!full.empty()) why += (why.empty() ? "" : "; ") + full;
  if (why.empty()) why = "gnuplot said nothing";
  if (status != 0) return "gnuplot failed (" + why + "); no plots";
  return "gnuplot did not write a whole " + broken->first + " (" + broken->second + "; " + why +
         "); the figures that are not whole were removed";
}

std::string png_file_problem(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "it is not there";
  std::string signature(8, '\0');
  in.read(signature.data(), 8);
  if (!in || signature != "\x89PNG\r\n\x1a\n") return "it does not begin as a PNG does";
  // Chunks: a 4-byte big-endian length, a 4-byte type, the data, a 4-byte CRC.
  for (bool first = true;; first = false) {
    std::string head(8, '\0');
    in.read(head.data(), 8);
    if (!in) return "it ends before its IEND chunk: it was cut short";
    const std::uint64_t length = big_endian(std::string_view(head).substr(0, 4));
    const std::string type = head.substr(4);
    if (first && type != "IHDR") return "it does not begin with an IHDR chunk";
    const auto skipped = static_cast<std::streamsize>(length + 4);
    in.ignore(skipped);
    if (in.gcount() != skipped) {
      return "its " + type + " chunk runs past the end of the file: it was cut short";
    }
    if (type == "IEND") break;
  }
  if (in.peek() != std::ifstream::traits_type::eof()) return "it goes on after its IEND chunk";
  return "";
}

std::string figure_file_problem(const std::filesystem::path& file) {
  const std::string extension = file.extension().string();
  if (extension == ".png") return png_file_problem(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) return "it is not there";
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto trimmed_end = bytes.find_last_not_of(" \t\r\n");
  const std::string_view body = trimmed_end == std::string::npos
                                    ? std::string_view()
                                    : std::string_view(bytes).substr(0, trimmed_end + 1);
  if (extension == ".pdf") {
    if (!body.starts_with("%PDF-")) return "it does not begin as a PDF does";
    if (!body.ends_with("%%EOF")) return "it does not end with %%EOF: it was cut short";
    return "";
  }
  if (extension == ".svg") {
    if (!body.starts_with("<?xml")) return "it does not begin as an SVG (XML) file does";
    if (!body.ends_with("</svg>")) return "it does not end with </svg>: it was cut short";
    return "";
  }
  return "it is not a figure wmr draws (png, pdf or svg)";
}

}  // namespace wmr
