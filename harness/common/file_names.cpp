#include "common/file_names.h"

#include <cstdint>
#include <optional>

namespace glgrade {
namespace {

// One code point from s at i (advanced past it), or nullopt for malformed or overlong UTF-8.
std::optional<uint32_t> next_code_point(std::string_view s, size_t* i) {
  const auto b = static_cast<unsigned char>(s[*i]);
  const int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
  if (extra < 0 || *i + extra >= s.size()) return std::nullopt;
  uint32_t cp = extra == 0 ? b : b & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) {
    const auto c = static_cast<unsigned char>(s[*i + k]);
    if ((c & 0xC0) != 0x80) return std::nullopt;
    cp = (cp << 6) | (c & 0x3F);
  }
  static constexpr uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
  if (cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return std::nullopt;
  *i += extra + 1;
  return cp;
}

bool is_safe(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// The base letter of a Latin letter with a diacritic, or 0.
char base_letter(uint32_t cp) {
  // U+00C0..U+00FF (Latin-1 letters), '\0' where there is no single base letter.
  static constexpr char kLatin1[] =
      "AAAAAAACEEEEIIII"     // C0-CF (Æ as A)
      "DNOOOOO\0OUUUUY\0s"   // D0-DF (× and Þ none, ß as s)
      "aaaaaaaceeeeiiii"     // E0-EF
      "dnooooo\0ouuuuy\0y";  // F0-FF
  if (cp >= 0xC0 && cp <= 0xFF) return kLatin1[cp - 0xC0];
  // U+0100..U+017F (Latin Extended-A): pairs upper/lower, ă ş ţ and the Central European ones.
  static constexpr char kExtA[] =
      "AaAaAaCcCcCcCcDd"   // 100-10F
      "DdEeEeEeEeEeGgGg"   // 110-11F
      "GgGgHhHhIiIiIiIi"   // 120-12F
      "IiJjJjKkkLlLlLlL"   // 130-13F
      "lLlNnNnNnnNnOoOo"   // 140-14F
      "OoOoRrRrRrSsSsSs"   // 150-15F
      "SsTtTtTtUuUuUuUu"   // 160-16F
      "UuUuWwYyYZzZzZzs";  // 170-17F
  if (cp >= 0x100 && cp <= 0x17F) return kExtA[cp - 0x100];
  switch (cp) {  // ș ț with the comma below, as Romanian writes them
    case 0x218:
      return 'S';
    case 0x219:
      return 's';
    case 0x21A:
      return 'T';
    case 0x21B:
      return 't';
  }
  return 0;
}

}  // namespace

std::string why_not_a_student_name(std::string_view name) {
  const std::string rename = "; rename the file";
  if (name.empty()) return "an empty file name";
  if (name.size() > kMaxStudentNameBytes)
    return "a file name of " + std::to_string(name.size()) + " bytes, more than " +
           std::to_string(kMaxStudentNameBytes) + rename + " to a shorter name";
  if (name == "." || name == "..") return "the name \"" + std::string(name) + "\"" + rename;
  if (name[0] == '.') return "a name starting with '.' (a hidden file)" + rename;
  for (size_t i = 0; i < name.size();) {
    const char c = name[i];
    if (c == '/' || c == '\\')
      return std::string("a name with '") + c + "' in it (a folder separator)" + rename;
    std::optional<uint32_t> cp = next_code_point(name, &i);
    if (!cp)
      return "a name that is not valid UTF-8 (save or zip it again as UTF-8, or" + rename +
             " with plain letters)";
    if (*cp < 0x20 || *cp == 0x7F || (*cp >= 0x80 && *cp < 0xA0))
      return "a name with a control character (code " + std::to_string(*cp) + ")" + rename;
  }
  return "";
}

std::string safe_file_name(std::string_view name) {
  std::string out;
  out.reserve(name.size());
  for (size_t i = 0; i < name.size();) {
    const char c = name[i];
    const size_t at = i;
    std::optional<uint32_t> cp = next_code_point(name, &i);
    if (!cp) {  // not a name a student can hand in; still made safe, byte by byte
      out += '_';
      i = at + 1;
      continue;
    }
    if (*cp < 0x80)
      out += is_safe(c) ? c : '_';
    else if (char b = base_letter(*cp))
      out += b;
    else
      out += '_';
  }
  if (!out.empty() && (out[0] == '-' || out[0] == '.')) out[0] = '_';
  return out;
}

}  // namespace glgrade
