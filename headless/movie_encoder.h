// Where the frames of `clogbox movie` go. MP4 (H.264, yuv420p) and GIF are encoded by the ffmpeg
// program, fed raw RGB frames through a pipe: no libav* linking, so no coupling to FFmpeg's
// library ABI, the program is found at run time and its absence is one clear message. PNG frames
// are written directly (stb). Every output is written under a temporary name beside the target
// and renamed into place only when complete: a failed or interrupted movie leaves nothing behind
// under the target's name.
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <memory>
#include <string>

#include "clogbox/render/image.h"

namespace clogbox::cli {

enum class MovieFormat { kMp4, kGif, kPngFrames };

// "mp4", "gif", "png-frames"; from --format, else from the extension (.gif -> gif, a name with no
// extension -> png-frames into that directory, anything else mp4). Throws UsageError on a
// contradiction (--format gif with a .mp4 name).
MovieFormat movie_format(const std::string& format, const std::string& path);
const char* movie_format_name(MovieFormat format);

// Throws UsageError unless the movie can be written at `path` (for png-frames: a directory that
// does not exist yet, or is empty, in a writable directory).
void check_movie_output(MovieFormat format, const std::string& path);

// The ffmpeg executable on PATH ($CLOGBOX_FFMPEG overrides), or "" when there is none.
std::string find_ffmpeg();
// Throws UsageError when `format` needs ffmpeg and there is none.
void require_ffmpeg(MovieFormat format);

class MovieWriter {
 public:
  // Starts the encoder (ffmpeg, or the frame directory). Throws UsageError when ffmpeg is needed
  // and missing, std::runtime_error when it cannot start.
  MovieWriter(MovieFormat format, const std::string& path, int width, int height, int fps);
  ~MovieWriter();  // without finish(): stops the encoder and removes the temporary output
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  // Appends one frame (width x height). Throws std::runtime_error when the encoder failed.
  void add(const render::Image& frame);
  // Waits for the encoder, checks it succeeded and renames the output into place.
  void finish();
  int frames() const { return frames_; }

 private:
  void stop_encoder();
  MovieFormat format_;
  std::string path_, tmp_, log_;
  int width_, height_, frames_ = 0;
  pid_t pid_ = -1;
  int fd_ = -1;
  bool finished_ = false;
};

}  // namespace clogbox::cli
