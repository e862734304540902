// A served box's server makes the OSMesa context its children start from, with the shader
// cache read from a database (common/mesa_cache.h, docs/sandbox.md "Served boxes"). What the
// children inherit must neither hang them (Mesa's cache writer thread is not in a child), nor
// carry anything from one child to the next (the cache's writable database and mappings), nor
// change a frame.
#include <gtest/gtest.h>

#include "harness.h"
#include "run/pool.h"
#include "sandbox/shader_cache.h"

namespace glgrade::testing {
namespace {
using Mode = sandbox::ShaderCache::Mode;

// Four states no reference drew: each a shader variant the child compiles and hands to Mesa's
// cache writer. Before the writer's condition variable was made new in each child, the second
// such hand-over waited for the server's writer thread forever.
std::string many_states_program(const std::string& mode) {
  const bool double_buffered = mode.find("AUX_DOUBLE") != std::string::npos;
  return aux_program("",
                     "glClearColor(0,0,0,1); glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"
                     "glEnable(GL_DEPTH_TEST);\n"
                     "glColor3f(1,0,0); glRectf(-0.9f,-0.9f,-0.3f,-0.3f);\n"
                     "glEnable(GL_BLEND); glBlendFunc(GL_ONE, GL_ONE);\n"
                     "glColor3f(0,1,0); glRectf(-0.5f,-0.5f,0.1f,0.1f); glDisable(GL_BLEND);\n"
                     "glEnable(GL_FOG); glFogi(GL_FOG_MODE, GL_LINEAR); glFogf(GL_FOG_END, 0.5f);\n"
                     "glColor3f(0,0,1); glRectf(-0.1f,-0.1f,0.5f,0.5f); glDisable(GL_FOG);\n"
                     "glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glNormal3f(0,0,1);\n"
                     "glRectf(0.3f,0.3f,0.9f,0.9f); glDisable(GL_LIGHTING);\n"
                     "glFlush();" +
                         std::string(double_buffered ? " auxSwapBuffers();" : ""),
                     "", mode.c_str());
}

class SharedContextTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(db_.empty()) << dir_.why;
    // A reference's run writes the database every served child then reads.
    Program ref{{{"patrat.c", red_square_program()}}, nullptr, true};
    ref.shader_cache = {Mode::write, db_};
    ASSERT_EQ(run(ref).run["verdict"], "ok");
    ASSERT_FALSE(sandbox::shader_databases(db_).empty());
    sandbox::Policy p;
    p.slot = 34;
    pool_ = std::make_unique<run::RunnerPool>(run::Install::from_build(), p,
                                              run::StepLimits().run, 1,
                                              sandbox::ShaderCache{Mode::read, db_},
                                              run::Serving::served);
  }
  void TearDown() override { pool_.reset(); }

  RunOut served(const std::string& source) {
    pool_->refill();
    Program p{{{"patrat.c", source}}, nullptr, true};
    p.pool = pool_.get();
    p.shader_cache = {Mode::read, db_};
    RunOut r = run(p);
    EXPECT_EQ(r.run.value("runner", ""), "served") << r.run.dump(1);
    return r;
  }
  static RunOut started(const std::string& source) {
    return run(Program{{{"patrat.c", source}}, nullptr, true});
  }

  ShaderDbDir dir_{"shared-ctx"};
  const std::string& db_ = dir_.db;
  std::unique_ptr<run::RunnerPool> pool_;
};

TEST_F(SharedContextTest, ChildrenCompilingShadersTheDatabaseLacksFinishAndDrawAsAStartedRun) {
  const std::string src = many_states_program("AUX_SINGLE | AUX_RGB | AUX_DEPTH");
  const RunOut cold = started(src);
  ASSERT_EQ(cold.run["verdict"], "ok") << cold.run.dump(1);
  for (int i = 0; i < 2; ++i) {
    const RunOut r = served(src);
    ASSERT_EQ(r.run["verdict"], "ok") << r.run.dump(1);
    EXPECT_EQ(r.run["captures"][0]["sha256"], cold.run["captures"][0]["sha256"]);
  }
}

TEST_F(SharedContextTest, EveryDisplayModeDrawsAsAStartedRun) {
  for (const char* mode :
       {"AUX_SINGLE | AUX_RGB", "AUX_SINGLE | AUX_RGB | AUX_DEPTH", "AUX_DOUBLE | AUX_RGB | AUX_DEPTH24",
        "AUX_SINGLE | AUX_RGBA | AUX_ALPHA", "AUX_SINGLE | AUX_RGB | AUX_DEPTH | AUX_STENCIL"}) {
    const std::string src = many_states_program(mode);
    const RunOut cold = started(src);
    const RunOut r = served(src);
    ASSERT_EQ(r.run["verdict"], "ok") << mode << "\n" << r.run.dump(1);
    EXPECT_EQ(r.run["captures"][0]["sha256"], cold.run["captures"][0]["sha256"]) << mode;
    EXPECT_EQ(r.run["window"]["display_mode"], cold.run["window"]["display_mode"]) << mode;
  }
}

// What a child finds open beyond its own channels is Mesa's: the read-only database, and the
// scratch one read through /dev/null. Nothing it may write, no memory it shares with the next.
TEST_F(SharedContextTest, NothingAChildCanWriteReachesTheNextChild) {
  const char* probe = R"(
#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>
int main(void) {
  int open_n = 0, writable = 0, shared = 0;
  for (int fd = 4; fd < 1024; fd++) {
    int fl = fcntl(fd, F_GETFL);
    if (fl == -1) continue;
    open_n++;
    if ((fl & O_ACCMODE) != O_RDONLY) { writable++; printf("writable %d\n", fd); }
    if (write(fd, "junk", 4) > 0) printf("wrote %d\n", fd);
  }
  FILE* m = fopen("/proc/self/maps", "r");
  char l[512], perms[8];
  while (fgets(l, sizeof l, m))
    if (sscanf(l, "%*s %7s", perms) == 1 && perms[1] == 'w' && perms[3] == 's') {
      shared++;
      printf("shared %s", l);
    }
  printf("open %d writable %d shared %d\n", open_n > 0, writable, shared);
  return 0;
}
)";
  const RunOut r = served(probe);
  EXPECT_EQ(r.run.value("stdout", ""), "open 1 writable 0 shared 0\n") << r.run.dump(1);
  const std::string src = many_states_program("AUX_SINGLE | AUX_RGB | AUX_DEPTH");
  const RunOut cold = started(src);
  const RunOut next = served(src);
  ASSERT_EQ(next.run["verdict"], "ok") << next.run.dump(1);
  EXPECT_EQ(next.run["captures"][0]["sha256"], cold.run["captures"][0]["sha256"]);
}

// gcc's build runs its constructors when the runner loads it, before the program's exit handler
// is in place: an exit there must not reach Mesa's, which would wait for the server's writer.
TEST_F(SharedContextTest, AProgramThatExitsBeforeItsMainEndsAsAStartedRunDoes) {
  const char* early = R"(
#include <stdio.h>
#include <stdlib.h>
__attribute__((constructor)) static void early(void) { printf("early\n"); exit(3); }
int main(void) { printf("main\n"); return 0; }
)";
  const RunOut cold = started(early);
  const RunOut r = served(early);
  EXPECT_EQ(r.run["verdict"], cold.run["verdict"]) << r.run.dump(1);
  EXPECT_EQ(r.run["verdict"], "runtime_error");
  EXPECT_EQ(r.run.value("stdout", ""), "early\n");
  EXPECT_EQ(r.run["run"]["detail"], cold.run["run"]["detail"]);
}

}  // namespace
}  // namespace glgrade::testing
