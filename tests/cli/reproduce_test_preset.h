// The tiny preset the `clogbox reproduce` tests run, its small figure sizes, and the command line.
#pragma once

#include <string>
#include <vector>

#include "cli_helpers.h"

namespace clitest {

// 4 shapes (Figure 1's three and disks) x 2 apertures x 3 runs = 24 runs of a tiny silo.
inline const char* kPreset = R"({
  "description": "test preset: a tiny silo",
  "sweep": {"shapes": "disk,triangle,square,pentagon", "apertures": "2.5,3.5", "runs": 3},
  "config": {"grains": 60, "width": 8, "height": 12, "clog-timeout": 0.5, "seed": 3},
  "figures": {"figure2_aperture": 3.5, "montage_aperture": 2.5,
              "montage_shapes": "triangle,square,pentagon", "ns": [15, 50],
              "note": "test preset: 60 grains"}
})";

inline std::vector<std::string> small_figures() {
  return {"--figure2-size", "600x450", "--figure3-size", "800x400",
          "--montage-size", "600x300", "--supersample",  "1"};
}

inline std::vector<std::string> reproduce(const std::string& preset, const std::string& out,
                                          std::vector<std::string> extra = {}) {
  return concat(concat({"reproduce", "--preset", preset, "--out", out, "--quiet"}, extra),
                small_figures());
}

}  // namespace clitest
