#pragma once
// Typed render errors. Each message names what was wrong: the field or JSON path, the
// value and the rule it broke, so a bad scene file or pool value is fixed from the log.

#include <stdexcept>
#include <string>

namespace aquapool::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The projector element cannot give a camera (eye on the screen plane, degenerate
// window, bad near/far, non-finite values).
class CameraError : public RenderError {
 public:
  using RenderError::RenderError;
};

// A scene file or effect parameter is invalid; the message starts with its JSON path.
class SceneError : public RenderError {
 public:
  using RenderError::RenderError;
};

// The off-screen GL context could not be created or used.
class ContextError : public RenderError {
 public:
  using RenderError::RenderError;
};

// An image could not be read, written or compared.
class ImageError : public RenderError {
 public:
  using RenderError::RenderError;
};

}  // namespace aquapool::render
