// Students' file names, as they hand them in from Windows (`lab 2 pătrat.c`, `PATRAT.C`,
// `Tema1.CPP`, ș and ț in comma or cedilla form), and the safe names glgrade stages them under.
// Pure functions, shared by the host's staging (sandbox/upload.h) and by the runtime, which
// finds a data file the program names by the student's spelling under its staged name.
#pragma once

#include <string>
#include <string_view>

namespace glgrade {

inline constexpr size_t kMaxStudentNameBytes = 255;  // one component, as file systems allow

// Why one component of a student's file name cannot be taken, or "": not valid UTF-8, empty,
// over 255 bytes, `.`/`..` or starting with '.', or holding '/', '\', NUL or a control
// character. The message says what to rename.
std::string why_not_a_student_name(std::string_view name);

// The name a component is staged under: letters with diacritics as their base letter (ă â î ș ş
// ț ţ and the other Latin letters of Central and Western Europe), every other character
// outside [A-Za-z0-9._-] as '_', and a leading '-' as '_'. A name that is safe already stays as
// it is. Deterministic, so the runtime can apply it to the spelling a program uses.
std::string safe_file_name(std::string_view name);

}  // namespace glgrade
