#pragma once

namespace glgrade::shapes {
// Forgets the teapot lists (their context is gone).
void ResetTeapot();
}  // namespace glgrade::shapes
