#include "harness.h"

#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "run/run.h"
#include "run/shader_db.h"

namespace glgrade::testing {
namespace fs = std::filesystem;

std::array<int, 3> Png::at(int x, int y) const {
  const unsigned char* p = rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
  return {p[0], p[1], p[2]};
}

static bool near(std::array<int, 3> a, std::array<int, 3> b, int tol) {
  return std::abs(a[0] - b[0]) <= tol && std::abs(a[1] - b[1]) <= tol &&
         std::abs(a[2] - b[2]) <= tol;
}

std::array<int, 4> Png::bbox(std::array<int, 3> c, int tol) const {
  std::array<int, 4> b = {-1, -1, -1, -1};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (near(at(x, y), c, tol)) {
        if (b[0] < 0 || x < b[0]) b[0] = x;
        if (b[1] < 0) b[1] = y;
        if (x > b[2]) b[2] = x;
        b[3] = y;
      }
  return b;
}

long Png::count(std::array<int, 3> c, int tol) const {
  long n = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) n += near(at(x, y), c, tol);
  return n;
}

std::string bmp24(int w, int h, const std::string& rows) {
  std::string bmp = {'B', 'M'};
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) bmp += static_cast<char>(v >> (8 * i));
  };
  auto u16 = [&](uint16_t v) {
    bmp += static_cast<char>(v);
    bmp += static_cast<char>(v >> 8);
  };
  const auto size = static_cast<uint32_t>(rows.size());
  for (uint32_t v : {54 + size, 0u, 54u, 40u, static_cast<uint32_t>(w), static_cast<uint32_t>(h)})
    u32(v);
  u16(1);
  u16(24);
  for (uint32_t v : {0u, size, 0u, 0u, 0u, 0u}) u32(v);
  return bmp + rows;
}

ScratchDir::ScratchDir(const std::string& name) {
  std::string tmpl =
      (std::filesystem::temp_directory_path() / ("glgrade-" + name + "-XXXXXX")).string();
  path = ::mkdtemp(tmpl.data());
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

ShaderDbDir::ShaderDbDir(const std::string& name) : ScratchDir(name) {
  ::chmod(path.c_str(), 0755);
  db = run::shader_db_folder(path, &why);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

RunOut run(const Program& p) {
  char tmpl[] = "/tmp/glgrade-test-XXXXXX";
  std::string dir = ::mkdtemp(tmpl);
  run::Options o;
  for (const auto& [name, content] : p.files) {
    std::ofstream(dir + "/" + name, std::ios::binary) << content;
    o.files.push_back(dir + "/" + name);
  }
  if (!p.script.is_null()) {
    o.script = script::parse(p.script);
    o.script_given = true;
  }
  o.out_dir = dir + "/out";
  o.compiler = p.compiler;
  o.pool = p.pool;
  if (p.wall_seconds > 0) o.limits.run.wall_seconds = p.wall_seconds;
  o.shader_cache = p.shader_cache;
  o.policy.isolation =
      p.sandboxed ? sandbox::Isolation::sandboxed : sandbox::Isolation::unsafe_none;
  RunOut r;
  r.out_dir = o.out_dir;
  try {
    r.run = run::run(o);
  } catch (...) {  // bad input: the folder goes too
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  for (const auto& c : r.run["captures"]) {
    std::string path = o.out_dir + "/" + c["file"].get<std::string>();
    auto in = OIIO::ImageInput::open(path);
    if (!in) continue;
    Png img;
    img.width = in->spec().width;
    img.height = in->spec().height;
    // Opaque frames are written as RGB: their channels into RGBA pixels, alpha left at 255.
    img.rgba.assign(static_cast<size_t>(img.width) * img.height * 4, 255);
    const int channels = std::min(in->spec().nchannels, 4);
    in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, img.rgba.data(), /*xstride=*/4);
    r.frames[c["name"].get<std::string>()] = std::move(img);
  }
  // Everything a test looks at is in memory now; GLGRADE_KEEP_TEST_OUT keeps the files.
  if (!std::getenv("GLGRADE_KEEP_TEST_OUT")) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return r;
}

std::string aux_program(const std::string& globals, const std::string& display,
                        const std::string& main_setup, const char* mode) {
  return std::string(
             "#include \"glos.h\"\n#include <GL/gl.h>\n#include <GL/glu.h>\n"
             "#include <GL/glaux.h>\n") +
         globals + "\nvoid CALLBACK display(void) {\n" + display + "\n}\n" +
         "void main(void) {\n  auxInitDisplayMode(" + mode +
         ");\n  auxInitPosition(0, 0, 200, 200);\n  auxInitWindow(\"test\");\n" + main_setup +
         "\n  auxMainLoop(display);\n}\n";
}

std::string red_square_program() {
  return aux_program("",
                     "glClearColor(0,0,0,1); glClear(GL_COLOR_BUFFER_BIT); glColor3f(1,0,0);\n"
                     "glRectf(50, 50, 150, 150); glFlush();",
                     "");
}

}  // namespace glgrade::testing
