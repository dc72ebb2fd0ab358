// Where whipple's installed files are found at run time: nothing of the build or source tree
// is compiled in. `cmake --install` puts the data (bicycles, the paper's values) and the plot
// script under <prefix>/share/whipple beside <prefix>/bin and <prefix>/lib; the build tree
// mirrors that layout, so a program finds them the same way built or installed.
#pragma once

#include <filesystem>

namespace whipple {

/// The folder holding data/ and plot_figures.py: $WHIPPLE_SHARE_DIR when set, else
/// <folder of the running program>/../share/whipple. A program of another project that reads
/// whipple's data (validate(), the measured bicycles) sets WHIPPLE_SHARE_DIR to
/// <whipple's prefix>/share/whipple unless it is installed beside whipple.
/// @throws InputError naming the places looked in when the folder does not exist.
std::filesystem::path share_directory();

/// share_directory() / "data": bicycles/ and reference/.
std::filesystem::path data_directory();

/// The folder of three.js that the animation pages inline (Debian's libjs-three:
/// three.min.js, and OrbitControls.js in examples/js/controls/): $WHIPPLE_THREE_DIR when set,
/// else /usr/share/javascript/three.
/// @throws InputError naming the folder and how to give another when three.min.js is not in it.
std::filesystem::path three_directory();

}  // namespace whipple
