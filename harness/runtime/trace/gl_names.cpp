#include "gl_names.h"

#include <cstdio>

namespace glgrade::trace::names {
namespace {

#define N(e) \
  Named {    \
    e, #e    \
  }

constexpr Named kCompareFuncTable[] = {
    N(GL_NEVER),   N(GL_LESS),     N(GL_EQUAL),  N(GL_LEQUAL),
    N(GL_GREATER), N(GL_NOTEQUAL), N(GL_GEQUAL), N(GL_ALWAYS),
};
constexpr Named kFaceTable[] = {N(GL_FRONT), N(GL_BACK), N(GL_FRONT_AND_BACK)};
constexpr Named kFrontFaceTable[] = {N(GL_CW), N(GL_CCW)};
constexpr Named kPolygonModeTable[] = {N(GL_POINT), N(GL_LINE), N(GL_FILL)};
constexpr Named kShadeModelTable[] = {N(GL_FLAT), N(GL_SMOOTH)};
constexpr Named kBlendFactorTable[] = {
    N(GL_ZERO),
    N(GL_ONE),
    N(GL_SRC_COLOR),
    N(GL_ONE_MINUS_SRC_COLOR),
    N(GL_SRC_ALPHA),
    N(GL_ONE_MINUS_SRC_ALPHA),
    N(GL_DST_ALPHA),
    N(GL_ONE_MINUS_DST_ALPHA),
    N(GL_DST_COLOR),
    N(GL_ONE_MINUS_DST_COLOR),
    N(GL_SRC_ALPHA_SATURATE),
    N(GL_CONSTANT_COLOR),
    N(GL_ONE_MINUS_CONSTANT_COLOR),
    N(GL_CONSTANT_ALPHA),
    N(GL_ONE_MINUS_CONSTANT_ALPHA),
};
constexpr Named kColorMaterialModeTable[] = {
    N(GL_AMBIENT), N(GL_DIFFUSE), N(GL_SPECULAR), N(GL_EMISSION), N(GL_AMBIENT_AND_DIFFUSE),
};
constexpr Named kTexFilterTable[] = {
    N(GL_NEAREST),
    N(GL_LINEAR),
    N(GL_NEAREST_MIPMAP_NEAREST),
    N(GL_LINEAR_MIPMAP_NEAREST),
    N(GL_NEAREST_MIPMAP_LINEAR),
    N(GL_LINEAR_MIPMAP_LINEAR),
};
constexpr Named kTexWrapTable[] = {
    N(GL_CLAMP), N(GL_REPEAT), N(GL_CLAMP_TO_EDGE), N(GL_CLAMP_TO_BORDER), N(GL_MIRRORED_REPEAT),
};
constexpr Named kTexEnvModeTable[] = {
    N(GL_MODULATE), N(GL_DECAL), N(GL_BLEND), N(GL_REPLACE), N(GL_ADD), N(GL_COMBINE),
};
constexpr Named kInternalFormatTable[] = {
    N(GL_ALPHA),
    N(GL_LUMINANCE),
    N(GL_LUMINANCE_ALPHA),
    N(GL_INTENSITY),
    N(GL_RGB),
    N(GL_RGBA),
    N(GL_R3_G3_B2),
    N(GL_RGB4),
    N(GL_RGB5),
    N(GL_RGB8),
    N(GL_RGB10),
    N(GL_RGB12),
    N(GL_RGB16),
    N(GL_RGBA2),
    N(GL_RGBA4),
    N(GL_RGB5_A1),
    N(GL_RGBA8),
    N(GL_RGB10_A2),
    N(GL_RGBA12),
    N(GL_RGBA16),
    N(GL_ALPHA4),
    N(GL_ALPHA8),
    N(GL_LUMINANCE4),
    N(GL_LUMINANCE8),
    N(GL_LUMINANCE4_ALPHA4),
    N(GL_LUMINANCE8_ALPHA8),
    N(GL_INTENSITY4),
    N(GL_INTENSITY8),
    N(GL_DEPTH_COMPONENT),
    N(GL_RED),
    N(GL_RG),
    N(GL_BGR),
    N(GL_BGRA),
    N(GL_COMPRESSED_RGB),
    N(GL_COMPRESSED_RGBA),
};
constexpr Named kMatrixModeTable[] = {N(GL_MODELVIEW), N(GL_PROJECTION), N(GL_TEXTURE),
                                      N(GL_COLOR)};
constexpr Named kErrorTable[] = {
    N(GL_NO_ERROR),       N(GL_INVALID_ENUM),
    N(GL_INVALID_VALUE),  N(GL_INVALID_OPERATION),
    N(GL_STACK_OVERFLOW), N(GL_STACK_UNDERFLOW),
    N(GL_OUT_OF_MEMORY),  N(GL_INVALID_FRAMEBUFFER_OPERATION),
};
constexpr Named kCapabilitiesTable[] = {
    N(GL_DEPTH_TEST),
    N(GL_CULL_FACE),
    N(GL_LIGHTING),
    N(GL_COLOR_MATERIAL),
    N(GL_NORMALIZE),
    N(GL_RESCALE_NORMAL),
    N(GL_AUTO_NORMAL),
    N(GL_BLEND),
    N(GL_TEXTURE_1D),
    N(GL_TEXTURE_2D),
    N(GL_TEXTURE_3D),
    N(GL_TEXTURE_GEN_S),
    N(GL_TEXTURE_GEN_T),
    N(GL_TEXTURE_GEN_R),
    N(GL_TEXTURE_GEN_Q),
    N(GL_FOG),
    N(GL_ALPHA_TEST),
    N(GL_STENCIL_TEST),
    N(GL_SCISSOR_TEST),
    N(GL_POLYGON_OFFSET_FILL),
    N(GL_POLYGON_OFFSET_LINE),
    N(GL_POLYGON_OFFSET_POINT),
    N(GL_POINT_SMOOTH),
    N(GL_LINE_SMOOTH),
    N(GL_POLYGON_SMOOTH),
    N(GL_LINE_STIPPLE),
    N(GL_POLYGON_STIPPLE),
    N(GL_DITHER),
    N(GL_COLOR_LOGIC_OP),
    N(GL_MAP1_VERTEX_3),
    N(GL_MAP1_VERTEX_4),
    N(GL_MAP1_COLOR_4),
    N(GL_MAP1_NORMAL),
    N(GL_MAP1_TEXTURE_COORD_1),
    N(GL_MAP1_TEXTURE_COORD_2),
    N(GL_MAP2_VERTEX_3),
    N(GL_MAP2_VERTEX_4),
    N(GL_MAP2_COLOR_4),
    N(GL_MAP2_NORMAL),
    N(GL_MAP2_TEXTURE_COORD_1),
    N(GL_MAP2_TEXTURE_COORD_2),
};

#undef N

}  // namespace

std::string of(GLenum value, std::span<const Named> table) {
  for (const Named& n : table) {
    if (n.value == value) return n.name;
  }
  // glTexImage2D(..., 3, ...) in older lab code: GL keeps the component count as given.
  if (table.data() == kInternalFormatTable && value >= 1 && value <= 4) {
    return std::to_string(value);
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", value);
  return hex;
}

const std::span<const Named> kCompareFunc{kCompareFuncTable};
const std::span<const Named> kFace{kFaceTable};
const std::span<const Named> kFrontFace{kFrontFaceTable};
const std::span<const Named> kPolygonMode{kPolygonModeTable};
const std::span<const Named> kShadeModel{kShadeModelTable};
const std::span<const Named> kBlendFactor{kBlendFactorTable};
const std::span<const Named> kColorMaterialMode{kColorMaterialModeTable};
const std::span<const Named> kTexFilter{kTexFilterTable};
const std::span<const Named> kTexWrap{kTexWrapTable};
const std::span<const Named> kTexEnvMode{kTexEnvModeTable};
const std::span<const Named> kInternalFormat{kInternalFormatTable};
const std::span<const Named> kMatrixMode{kMatrixModeTable};
const std::span<const Named> kError{kErrorTable};
const std::span<const Named> kCapabilities{kCapabilitiesTable};

}  // namespace glgrade::trace::names
