// Pieces shared by the rendering commands (snapshot, figure1, batch --snapshots): picture sizes,
// output paths checked before any simulation runs, and PNG writing with usage-error reporting.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "clogbox/config.h"
#include "clogbox/frame.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/draw_list.h"
#include "clogbox/render/image.h"
#include "clogbox/render/style.h"

namespace CLI {
class App;
}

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

// What a picture file is: a PNG drawn off-screen through GL, or an SVG written from the same draw
// list with no GL at all.
enum class PictureFormat { kPng, kSvg };

// From --format ("png", "svg" or empty) and the file's extension: empty --format takes .svg as
// SVG and anything else as PNG; a --format contradicting a .png or .svg extension is a UsageError.
PictureFormat picture_format(const std::string& format, const std::string& path,
                             const std::string& flag);
const char* picture_extension(PictureFormat format);  // "png" or "svg"
// Adds --format png|svg to a command that writes pictures.
void add_format_flag(CLI::App& app, std::string& format);

// The picture of `list` (covering width x height pixels) written atomically in `format`; PNG
// through the off-screen context (start_gl() first), SVG without GL. Failures are UsageErrors
// naming `flag`.
void write_picture(const render::DrawList& list, int width, int height, int supersample,
                   PictureFormat format, const std::string& path, const std::string& flag);

// What a picture of a silo looks like, as the flags of snapshot, movie and batch --snapshots give
// it.
// The snapshot's default picture sizes, as its --size help says.
inline constexpr const char* kSnapshotDefaultSizes =
    "1600x1200 for the aperture view, 480x1600 for the silo";

struct LookOptions {
  std::string size;  // empty: the view's default
  std::string view = "aperture";
  std::string color = "plain";
  double window = 0;
  int supersample = 3;
  std::string label;

  render::View parsed_view() const;
  ImageSize parsed_size(const std::string& flag) const;
  render::Style style(ImageSize size) const;
  // The camera of a picture of `size` showing `frame`.
  render::Camera camera(const Frame& frame, ImageSize size, const render::Style& style) const;
  // The scene of `frame` into `list`; returns the picture's size.
  ImageSize scene(const Frame& frame, const std::string& size_flag, render::DrawList& list) const;
  render::Image draw(const Frame& frame, const std::string& size_flag) const;  // off-screen GL
};
// --size, --view, --color, --window, --supersample, each name after "--" + prefix.
// `default_sizes` is the --size help's default, e.g. "1600x1200 for the aperture view, ...".
void add_look_flags(CLI::App& app, LookOptions& o, const std::string& prefix,
                    const std::string& default_sizes = kSnapshotDefaultSizes);

// The name of the PNG of one clog of a batch: snapshot_<shape>_D<D>_run<run>.png.
std::string snapshot_file_name(Shape shape, double aperture, int64_t run);

}  // namespace clogbox::cli
