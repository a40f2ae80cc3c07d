#include "movie_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "cmd_snapshot.h"
#include "usage_error.h"

extern char** environ;

namespace clogbox::cli {

namespace fs = std::filesystem;

MovieFormat movie_format(const std::string& format, const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  MovieFormat by_ext = ext == ".gif" ? MovieFormat::kGif
                       : ext.empty() ? MovieFormat::kPngFrames
                                     : MovieFormat::kMp4;
  if (format.empty()) return by_ext;
  const MovieFormat f = format == "gif"          ? MovieFormat::kGif
                        : format == "png-frames" ? MovieFormat::kPngFrames
                                                 : MovieFormat::kMp4;
  const bool named = ext == ".gif" || ext == ".mp4";
  if (named && f != by_ext)
    throw UsageError("--format " + format + ": --out " + path + " has the extension " + ext +
                     "; give a matching name or leave --format out");
  return f;
}

const char* movie_format_name(MovieFormat format) {
  return format == MovieFormat::kGif ? "gif" : format == MovieFormat::kMp4 ? "mp4" : "png-frames";
}

void check_movie_output(MovieFormat format, const std::string& path) {
  if (format != MovieFormat::kPngFrames) {
    check_output_path(path, "--out");
    return;
  }
  std::error_code ec;
  if (fs::exists(path, ec) && !(fs::is_directory(path, ec) && fs::is_empty(path, ec)))
    throw UsageError("--out " + path +
                     ": exists; --format png-frames writes a new (or empty) directory");
  const std::string parent = fs::path(path).parent_path().string();
  check_output_path((fs::path(parent.empty() ? "." : parent) / "frames").string(), "--out");
}

std::string find_ffmpeg() {
  if (const char* env = std::getenv("CLOGBOX_FFMPEG"); env && *env)
    return access(env, X_OK) == 0 ? env : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

void require_ffmpeg(MovieFormat format) {
  if (format == MovieFormat::kPngFrames || !find_ffmpeg().empty()) return;
  throw UsageError("--format " + std::string(movie_format_name(format)) +
                   ": the ffmpeg program is not on PATH (Debian: apt-get install ffmpeg); "
                   "--format png-frames needs no ffmpeg");
}

namespace {

std::string temporary_name(const std::string& path, const std::string& suffix) {
  const fs::path p(path);
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "." + std::string at -O3.
  std::string name = ".";
  name += p.filename().string();
  name += ".tmp-" + std::to_string(getpid()) + suffix;
  return (p.parent_path() / name).string();
}

// The ffmpeg command for raw RGB frames on stdin: H.264 in MP4 (yuv420p, what every player
// takes), or a GIF with its own palette (two passes inside one filter graph).
std::vector<std::string> ffmpeg_args(const std::string& exe, MovieFormat format, int w, int h,
                                     int fps, const std::string& out) {
  std::vector<std::string> a = {exe,          "-hide_banner",
                                "-loglevel",  "error",
                                "-nostdin",   "-y",
                                "-f",         "rawvideo",
                                "-pix_fmt",   "rgb24",
                                "-s",         std::to_string(w) + "x" + std::to_string(h),
                                "-framerate", std::to_string(fps),
                                "-i",         "-"};
  if (format == MovieFormat::kMp4) {
    for (const char* s : {"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt",
                          "yuv420p", "-movflags", "+faststart", "-f", "mp4"})
      a.push_back(s);
  } else {
    for (const char* s :
         {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse", "-f", "gif"})
      a.push_back(s);
  }
  a.push_back(out);
  return a;
}

std::string last_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

MovieWriter::MovieWriter(MovieFormat format, const std::string& path, int width, int height,
                         int fps)
    : format_(format), path_(path), width_(width), height_(height) {
  if (format == MovieFormat::kPngFrames) {
    tmp_ = temporary_name(path, "");
    fs::create_directory(tmp_);
    return;
  }
  require_ffmpeg(format);
  const std::string exe = find_ffmpeg();
  tmp_ = temporary_name(path, format == MovieFormat::kGif ? ".gif" : ".mp4");
  log_ = temporary_name(path, ".log");
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], 0);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> args = ffmpeg_args(exe, format, width, height, fps, tmp_);
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[0]);
  if (rc != 0) {
    close(pipe_fds[1]);
    pid_ = -1;
    throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
  }
  fd_ = pipe_fds[1];
  // A dead encoder must be an error message, not a SIGPIPE that kills this process silently.
  signal(SIGPIPE, SIG_IGN);
}

MovieWriter::~MovieWriter() {
  if (finished_) return;
  stop_encoder();
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  if (!log_.empty()) fs::remove(log_, ec);
}

void MovieWriter::stop_encoder() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
}

void MovieWriter::add(const render::Image& frame) {
  if (format_ == MovieFormat::kPngFrames) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", frames_);
    render::write_png(frame, (fs::path(tmp_) / name).string());
    ++frames_;
    return;
  }
  std::vector<uint8_t> rgb(static_cast<size_t>(width_) * height_ * 3);
  for (size_t i = 0, n = static_cast<size_t>(width_) * height_; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = frame.rgba[i * 4 + c];
  size_t done = 0;
  while (done < rgb.size()) {
    const ssize_t n = write(fd_, rgb.data() + done, rgb.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      stop_encoder();
      const std::string why = last_line_of(log_);
      throw std::runtime_error("ffmpeg stopped taking frames" + (why.empty() ? "" : ": " + why));
    }
    done += static_cast<size_t>(n);
  }
  ++frames_;
}

void MovieWriter::finish() {
  if (format_ != MovieFormat::kPngFrames) {
    close(fd_);
    fd_ = -1;
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      const std::string why = last_line_of(log_);
      throw std::runtime_error("ffmpeg failed" + (why.empty() ? "" : ": " + why));
    }
    std::error_code ec;
    fs::remove(log_, ec);
    log_.clear();
  } else if (fs::is_directory(path_)) {
    fs::remove(path_);  // an empty directory (check_movie_output refuses others)
  }
  // Not write_file_atomically: the movie never passes through this process's memory (ffmpeg
  // streams it into tmp_, or tmp_ is a directory of frames), so only the rename is shared.
  fs::rename(tmp_, path_);
  finished_ = true;
}

}  // namespace clogbox::cli
