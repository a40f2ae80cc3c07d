#include "gl_flag.h"

#include <CLI/CLI.hpp>
#include <stdexcept>

#include "offscreen/offscreen_context.h"

namespace clogbox::cli {

namespace {

std::string built_list() {
  std::string s;
  for (offscreen::Backend b : offscreen::built_backends())
    s += (s.empty() ? "" : ", ") + std::string(offscreen::backend_name(b));
  return s;
}

}  // namespace

std::optional<DrawingBackend> drawing_backend() {
  const auto gl = offscreen::resolved_backend();
  if (!gl) return std::nullopt;
  return DrawingBackend{offscreen::backend_name(*gl),
                        offscreen::backend_name(offscreen::requested_backend()),
                        offscreen::resolved_backend_description()};
}

void add_gl_flag(CLI::App& app) {
  const CLI::Validator valid(
      [](std::string& text) -> std::string {
        const auto backend = offscreen::parse_backend(text);
        if (!backend) return "unknown GL backend '" + text + "'; allowed: auto, " + built_list();
        if (!offscreen::is_built(*backend))
          return "this clogbox was built without the " + text + " backend; allowed: auto, " +
                 built_list();
        return "";
      },
      "auto|" +
          [] {
            std::string s;
            for (offscreen::Backend b : offscreen::built_backends())
              s += (s.empty() ? "" : "|") + std::string(offscreen::backend_name(b));
            return s;
          }());
  app.add_option_function<std::string>(
         "--gl",
         [](const std::string& text) {
           offscreen::request_backend(offscreen::parse_backend(text).value());
         },
         "off-screen OpenGL: egl (Mesa's surfaceless EGL), osmesa, or auto (EGL if it "
         "initialises, else OSMesa) [default: auto]")
      ->check(valid)
      ->type_name("BACKEND");
}

void start_gl() {
  try {
    offscreen::resolve_backend();
  } catch (const offscreen::OffscreenError& e) {
    throw std::runtime_error(std::string("--gl ") +
                             offscreen::backend_name(offscreen::requested_backend()) + ": " +
                             e.what());
  }
}

std::string version_text() {
  std::string text = std::string("clogbox ") + CLOGBOX_VERSION +
                     "\noff-screen GL backends built: " + built_list() + "\n";
  try {
    offscreen::resolve_backend();
    text += "off-screen GL here (--gl auto): " + offscreen::resolved_backend_description();
  } catch (const offscreen::OffscreenError& e) {
    text += std::string("off-screen GL here (--gl auto): none works: ") + e.what();
  }
  return text;
}

}  // namespace clogbox::cli
