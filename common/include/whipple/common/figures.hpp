// Figures (the validation report's, a study's): whipple writes the data behind each figure
// as CSV, then one run of plot_figures.py (installed beside the data,
// whipple/common/installation.hpp) draws them all as PNG and SVG with matplotlib.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/common/atomic_file.hpp"  // OutputError

namespace whipple {

/// A table of numbers with a header, written as CSV with 17 significant digits.
struct CsvTable {
  std::vector<std::string> header;        ///< column names with units, e.g. "v [m/s]"
  std::vector<std::vector<double>> rows;  ///< each as long as the header
};

/// `table` as CSV text: the header, then each row, numbers with 17 significant digits.
std::string csv_text(const CsvTable& table);

/// Writes `table` to `path` (atomically). @throws OutputError.
void write_csv(const std::filesystem::path& path, const CsvTable& table);

/// One figure for plot_figures.py: its kind selects the drawing function there.
struct FigureSpec {
  /// "eigenvalues", "figure4", "lean", "energy" (the validation report's); "outcome_map",
  /// "time_map", "boundary" (a study's); "turn_plane", "turn_curve", "turn_stability_map" (`whipple turns`);
  /// "bode" (`whipple bode`); "phasors" (`whipple modes`); "eigenvalues_compare" (`whipple
  /// eigen --bicycle B1,B2,... --figure`); "bicycle_side" (`whipple draw`), "video"
  /// (`simulate --video`), both reading the animation page's data
  /// (whipple/animation/animation_data.hpp) as their one data file
  std::string kind;
  std::string stem;  ///< output names stem.png and stem.svg
  std::string title;
  std::vector<std::string> csv;       ///< the data files it reads, relative to the output dir
  std::string push;                   ///< "boundary": the pushed quantity and its unit
  std::vector<std::string> labels{};  ///< "eigenvalues_compare": each bicycle's name, in csv's order
  /// The files it writes, stem + each: a figure's PNG and SVG; a "video" (`simulate --video`)
  /// one of ".mp4", ".gif".
  std::vector<std::string> extensions{".png", ".svg"};
  int fps{};     ///< "video": frames per second
  int width{};   ///< "video": frame width [pixels]
  int height{};  ///< "video": frame height [pixels]
};

/// The executables called `name` in the folders of PATH, in PATH's order (where a program
/// started by name is looked up: python3 for find_python, ffmpeg for matplotlib's FFMpegWriter).
std::vector<std::filesystem::path> programs_on_path(std::string_view name);

/// The Python interpreter that draws the figures: `given` when not empty, else
/// $WHIPPLE_PYTHON when set, else the first python3 on PATH that imports matplotlib and numpy
/// (a virtual environment's python3 may come before the system's, without them).
/// @throws OutputError when none is found.
std::filesystem::path find_python(const std::filesystem::path& given);

/// Runs plot_figures.py once with `python` on `figures` in `directory`; returns the figure
/// files written (stem + each of its extensions), relative to `directory`.
/// @throws OutputError when python fails or a figure file is missing.
std::vector<std::string> draw_figures(const std::filesystem::path& directory, const std::vector<FigureSpec>& figures,
                                      const std::filesystem::path& python);

}  // namespace whipple
