// auxCreateFont / auxDrawStr: the original turns the Windows system font into 256 glBitmap
// display lists (wglUseFontBitmaps) and draws strings with glCallLists at the current raster
// position. We rasterize a real font with FreeType the same way: monochrome bitmaps whose
// origin is on the baseline, each advancing the raster position by the glyph's advance.
#include <GL/glaux.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "cp1250.h"
#include "rt_font.h"
#include "rt_log.h"

namespace {

// Close to the Windows system font (13 px ascent, ~10 px capitals).
constexpr int kPixelSize = 13;
// Wide characters outside cp1250 get lists on demand, up to this many.
constexpr size_t kMaxExtraGlyphs = 2048;

struct FontState {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  bool tried = false;
  GLuint base = 0;  // 256 lists, one per cp1250 byte
  std::unordered_map<uint32_t, GLuint> extra;
};

FontState& State() {
  static FontState s;
  return s;
}

bool EnsureFace() {
  FontState& s = State();
  if (s.face) return true;
  if (s.tried) return false;
  s.tried = true;
  const char* env = std::getenv("GLGRADE_FONT");
  const char* path = env && *env ? env : GLGRADE_DEFAULT_FONT;
  if (FT_Init_FreeType(&s.library) != 0) {
    glgrade_rt_log("auxDrawStr: FreeType failed to initialise; text is not drawn");
    return false;
  }
  if (FT_New_Face(s.library, path, 0, &s.face) != 0 || !s.face) {
    s.face = nullptr;
    glgrade_rt_log("auxDrawStr: cannot load the font '%s'; text is not drawn", path);
    return false;
  }
  if (FT_Set_Pixel_Sizes(s.face, 0, kPixelSize) != 0) {
    glgrade_rt_log("auxDrawStr: the font '%s' has no %d px size; text is not drawn", path,
                   kPixelSize);
    FT_Done_Face(s.face);
    s.face = nullptr;
    return false;
  }
  return true;
}

bool Compiling() {
  GLint index = 0;
  glGetIntegerv(GL_LIST_INDEX, &index);
  return index != 0;
}

// Unpack state as glBitmap needs it for our tightly packed, MSB-first rows. Client state is
// not compiled into lists, so this holds both when we build our lists and when we emit into
// the program's.
struct PixelStoreGuard {
  PixelStoreGuard() {
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  }
  ~PixelStoreGuard() { glPopClientAttrib(); }
};

// One glyph as a glBitmap. Control characters draw nothing; code points the font lacks (and
// the unassigned cp1250 codes, passed as 0) draw the font's missing-glyph box.
void EmitGlyph(uint32_t cp) {
  if ((cp < 32 && cp != 0) || cp == 0x7F || !EnsureFace()) return;
  FT_Face face = State().face;
  const FT_UInt index = cp ? FT_Get_Char_Index(face, cp) : 0;
  if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_MONO | FT_LOAD_MONOCHROME) != 0)
    return;
  const FT_GlyphSlot g = face->glyph;
  const FT_Bitmap& bm = g->bitmap;
  const GLfloat advance = static_cast<GLfloat>((g->advance.x + 32) >> 6);
  const int w = static_cast<int>(bm.width), h = static_cast<int>(bm.rows);
  if (w == 0 || h == 0 || bm.pixel_mode != FT_PIXEL_MODE_MONO || !bm.buffer) {
    glBitmap(0, 0, 0, 0, advance, 0, nullptr);
    return;
  }
  // FreeType rows run top-down (positive pitch); glBitmap's run bottom-up.
  const int row_bytes = (w + 7) / 8;
  const int pitch = bm.pitch < 0 ? -bm.pitch : bm.pitch;
  std::vector<GLubyte> bits(static_cast<size_t>(row_bytes) * h);
  for (int r = 0; r < h; r++) {
    const int src_row = bm.pitch >= 0 ? h - 1 - r : r;
    std::memcpy(&bits[static_cast<size_t>(r) * row_bytes], bm.buffer + src_row * pitch, row_bytes);
  }
  glBitmap(w, h, static_cast<GLfloat>(-g->bitmap_left), static_cast<GLfloat>(h - g->bitmap_top),
           advance, 0, bits.data());
}

// Builds the 256 byte lists unless the program is compiling a list of its own right now.
bool EnsureLists() {
  FontState& s = State();
  if (s.base) return true;
  if (Compiling() || !EnsureFace()) return false;
  const GLuint base = glGenLists(256);
  if (!base) return false;
  PixelStoreGuard guard;
  for (int b = 0; b < 256; b++) {
    glNewList(base + b, GL_COMPILE);
    EmitGlyph(glgrade_cp1250_to_unicode(static_cast<unsigned char>(b)));
    glEndList();
  }
  s.base = base;
  return true;
}

void DrawWideChar(uint32_t cp) {
  FontState& s = State();
  if (!EnsureFace()) return;
  const int byte = glgrade_unicode_to_cp1250(cp);
  if (byte >= 0 && s.base) {
    glCallList(s.base + byte);
    return;
  }
  if (auto it = s.extra.find(cp); it != s.extra.end()) {
    glCallList(it->second);
    return;
  }
  PixelStoreGuard guard;
  GLuint list = 0;
  if (!Compiling() && s.extra.size() < kMaxExtraGlyphs) list = glGenLists(1);
  if (!list) {
    EmitGlyph(cp);
    return;
  }
  glNewList(list, GL_COMPILE);
  EmitGlyph(cp);
  glEndList();
  s.extra.emplace(cp, list);
  glCallList(list);
}

}  // namespace

extern "C" {

void APIENTRY auxCreateFont(void) {
  EnsureLists();
}

void APIENTRY auxDrawStrA(LPCSTR s) {
  if (!s || !*s) return;
  if (EnsureLists()) {
    glPushAttrib(GL_LIST_BIT);
    glListBase(State().base);
    glCallLists(static_cast<GLsizei>(std::strlen(s)), GL_UNSIGNED_BYTE, s);
    glPopAttrib();
    return;
  }
  PixelStoreGuard guard;
  for (; *s; ++s) EmitGlyph(glgrade_cp1250_to_unicode(static_cast<unsigned char>(*s)));
}

void APIENTRY auxDrawStrW(LPCWSTR s) {
  if (!s || !*s) return;
  EnsureLists();
  for (; *s; ++s) {
    uint32_t cp = static_cast<uint32_t>(*s);
    // Windows wide strings are UTF-16.
    if (cp >= 0xD800 && cp < 0xDC00 && s[1] >= 0xDC00 && s[1] < 0xE000) {
      cp = 0x10000 + ((cp - 0xD800) << 10) + (static_cast<uint32_t>(s[1]) - 0xDC00);
      ++s;
    }
    DrawWideChar(cp);
  }
}

// Also drops the face, so a changed GLGRADE_FONT takes effect on the next string.
void glgrade_rt_font_reset(void) {
  FontState& s = State();
  s.base = 0;
  s.extra.clear();
  if (s.face) FT_Done_Face(s.face);
  if (s.library) FT_Done_FreeType(s.library);
  s.face = nullptr;
  s.library = nullptr;
  s.tried = false;
}

}  // extern "C"
