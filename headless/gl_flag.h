// `--gl auto|egl|osmesa`, the off-screen GL backend of every command that renders (snapshot,
// figure1, compare, plot, reproduce, batch --snapshots), and what `--version` says about it.
#pragma once

#include <optional>
#include <string>

#include "clogbox/batch_files.h"

namespace CLI {
class App;  // <CLI/CLI.hpp>: only gl_flag.cpp and the commands that add the flag need all of it
}

namespace clogbox::cli {

// Adds --gl to `app`. A backend this program was built without is refused at parse time (exit 2).
void add_gl_flag(CLI::App& app);

// Decides the backend now, before the command's work (so a missing EGL stops a batch before it
// runs, and metadata.json can say which one draws). Throws std::runtime_error (exit 1) when the
// requested backend cannot make a context here.
void start_gl();

// The backend decided so far (nothing before start_gl, or a snapshot, decided one), for
// metadata.json: what BatchRequest::drawing_backend and MergeRequest::drawing_backend ask.
std::optional<DrawingBackend> drawing_backend();

// The --version text: program version, the backends built, and the one `--gl auto` takes here.
std::string version_text();

}  // namespace clogbox::cli
