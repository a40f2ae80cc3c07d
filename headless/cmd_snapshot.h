// Pieces shared by the rendering commands (snapshot, figure1, batch --snapshots): picture sizes,
// output paths checked before any simulation runs, and PNG writing with usage-error reporting.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "clogbox/config.h"
#include "clogbox/render/image.h"

namespace clogbox::cli {

struct ImageSize {
  int width = 0, height = 0;
};

// "WxH" in pixels, each 16 to 16384. Throws UsageError naming `flag` and the text.
ImageSize parse_image_size(std::string_view text, const std::string& flag);

// Throws UsageError unless a file can be created at `path`: its directory exists and is writable,
// and `path` is not a directory. Run before simulating, so a typo costs nothing.
void check_output_path(const std::string& path, const std::string& flag);

// write_png (atomic), with failures reported as UsageError naming `flag`.
void write_image(const render::Image& image, const std::string& path, const std::string& flag);

// The name of the PNG of one clog of a batch: snapshot_<shape>_D<D>_run<run>.png.
std::string snapshot_file_name(Shape shape, double aperture, int64_t run);

}  // namespace clogbox::cli
