// A headless OpenGL context: no window, no display server, so rendering works in CI.
//
// A GPU's device of the EGL device platform is tried first (the way vendor drivers offer
// headless contexts), then Mesa's surfaceless EGL platform (llvmpipe on machines with no GPU),
// then software EGL devices. The context is OpenGL 3.3 core or later, with GL entry points
// loaded by libepoxy.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace gamecomic::render {

// No EGL display could give an OpenGL 3.3 core context. The message says what was tried and
// which Debian packages provide a headless driver.
class GlUnavailableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  // Creates the context and makes it current on the calling thread. Throws GlUnavailableError.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes the context current on the calling thread again (after another context was used).
  void makeCurrent();
  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), surfaceless".
  const std::string& description() const { return description_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string description_;
};

}  // namespace gamecomic::render
