// Which off-screen backend the process uses: chosen once (--gl, or EGL-then-OSMesa under auto) and
// kept for every context of every thread. Mixing them in one process is not allowed: under
// libglvnd, making a second vendor's context current on a thread behind the first one's back
// leaves the GL calls going to the wrong one.
#include "offscreen/offscreen_context.h"

#include <mutex>

namespace clogbox::offscreen {

namespace {

struct Choice {
  std::mutex mutex;
  Backend requested = Backend::kAuto;
  std::optional<Backend> resolved;
  std::string description;  // of the resolved backend (and, under kAuto, why not the others)
};

Choice& choice() {
  static Choice c;
  return c;
}

std::unique_ptr<OffscreenContext> create_with(Backend backend, int width, int height) {
#ifdef CLOGBOX_HAS_EGL
  if (backend == Backend::kEgl) return create_egl_context(width, height);
#endif
#ifdef CLOGBOX_HAS_OSMESA
  if (backend == Backend::kOsmesa) return create_osmesa_context(width, height);
#endif
  throw OffscreenError(std::string("this clogbox was built without the ") + backend_name(backend) +
                       " backend");
}

// Makes a small context with `backend` and describes it; throws OffscreenError.
std::string try_backend(Backend backend) {
  auto context = create_with(backend, 16, 16);
  return std::string(backend_name(backend)) + " (" + context->description() + ")";
}

}  // namespace

const char* backend_name(Backend backend) {
  switch (backend) {
    case Backend::kAuto:
      return "auto";
    case Backend::kEgl:
      return "egl";
    case Backend::kOsmesa:
      return "osmesa";
  }
  return "?";
}

std::optional<Backend> parse_backend(std::string_view name) {
  for (Backend b : {Backend::kAuto, Backend::kEgl, Backend::kOsmesa})
    if (name == backend_name(b)) return b;
  return std::nullopt;
}

std::vector<Backend> built_backends() {
  std::vector<Backend> list;
#ifdef CLOGBOX_HAS_EGL
  list.push_back(Backend::kEgl);
#endif
#ifdef CLOGBOX_HAS_OSMESA
  list.push_back(Backend::kOsmesa);
#endif
  return list;
}

bool is_built(Backend backend) {
  if (backend == Backend::kAuto) return true;
  for (Backend b : built_backends())
    if (b == backend) return true;
  return false;
}

void request_backend(Backend backend) {
  if (!is_built(backend))
    throw OffscreenError(std::string("this clogbox was built without the ") +
                         backend_name(backend) + " backend");
  Choice& c = choice();
  std::lock_guard<std::mutex> lock(c.mutex);
  if (c.resolved && backend != Backend::kAuto && backend != *c.resolved)
    throw OffscreenError(std::string("the ") + backend_name(*c.resolved) +
                         " backend is already in use in this process; cannot switch to " +
                         backend_name(backend));
  c.requested = backend;
}

Backend requested_backend() {
  Choice& c = choice();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.requested;
}

Backend resolve_backend() {
  Choice& c = choice();
  std::lock_guard<std::mutex> lock(c.mutex);
  if (c.resolved) return *c.resolved;
  if (c.requested != Backend::kAuto) {
    c.description = try_backend(c.requested);  // throws with the reason
    c.resolved = c.requested;
    return *c.resolved;
  }
  std::string failures;
  for (Backend b : built_backends()) {
    try {
      c.description = try_backend(b);
      c.resolved = b;
      if (!failures.empty()) c.description += "; not " + failures;
      return b;
    } catch (const OffscreenError& e) {
      failures += (failures.empty() ? "" : "; ") + std::string(backend_name(b)) + ": " + e.what();
    }
  }
  throw OffscreenError("no off-screen GL backend could be initialised (" + failures + ")");
}

std::string resolved_backend_description() {
  Choice& c = choice();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.resolved ? c.description : std::string();
}

std::optional<Backend> resolved_backend() {
  Choice& c = choice();
  std::lock_guard<std::mutex> lock(c.mutex);
  return c.resolved;
}

std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height) {
  return create_with(resolve_backend(), width, height);
}

}  // namespace clogbox::offscreen
