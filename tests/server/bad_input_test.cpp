// Bad input of every kind gets a clear 4xx with a JSON error, leaves nothing behind (no
// submission, no file, no job), and the server keeps serving everyone else: oversized and odd
// uploads, archives, wrong content types, malformed and deep JSON, slow clients, floods.
#include <archive.h>
#include <archive_entry.h>
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <dirent.h>
#include <cstdlib>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "service_fixture.h"

namespace glgrade::test {
namespace {

const std::string kReference = "reference_labs/lab02/app1_patrat.c";

std::string zip_of(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out;
  archive* a = archive_write_new();
  archive_write_set_format_zip(a);
  archive_write_open(
      a, &out, nullptr,
      [](archive*, void* o, const void* buf, size_t n) -> la_ssize_t {
        static_cast<std::string*>(o)->append(static_cast<const char*>(buf), n);
        return static_cast<la_ssize_t>(n);
      },
      nullptr);
  for (const auto& [name, data] : entries) {
    archive_entry* e = archive_entry_new();
    archive_entry_set_pathname(e, name.c_str());
    archive_entry_set_size(e, static_cast<la_int64_t>(data.size()));
    archive_entry_set_filetype(e, AE_IFREG);
    archive_entry_set_perm(e, 0644);
    archive_write_header(a, e);
    archive_write_data(a, data.data(), data.size());
    archive_entry_free(e);
  }
  archive_write_close(a);
  archive_write_free(a);
  return out;
}

class BadInputTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    svc_ = std::make_unique<TestService>(GetParam(), 0, [](server::Config& c) {
      c.header_timeout_seconds = 2;
      c.http_threads = 8;
    });
    ana_ = std::make_unique<Http>(svc_->user("ana"));
  }
  // A new client's GET /healthz: its status (0: no answer) and how long it waited.
  struct Answer {
    int status = 0;
    double seconds = 0;
  };
  Answer fresh_client_healthz() {
    const auto t0 = std::chrono::steady_clock::now();
    Http h(svc_->port());
    auto r = h.get("/healthz");
    return {r ? r->status : 0,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  }
  // The answer is the JSON error of `status`, and nothing was kept.
  void refused(const httplib::Result& r, int status, const std::string& words = "") {
    ASSERT_TRUE(r) << "no answer";
    EXPECT_EQ(r->status, status) << r->body;
    json e;
    ASSERT_NO_THROW(e = json::parse(r->body)) << r->body;
    EXPECT_EQ(e["error"]["status"], status);
    EXPECT_FALSE(e["error"]["message"].get<std::string>().empty());
    if (!words.empty())
      EXPECT_NE(e["error"]["message"].get<std::string>().find(words), std::string::npos) << r->body;
    EXPECT_TRUE(svc_->service().store().submissions({}).empty())
        << "a refused upload left a submission";
    EXPECT_EQ(svc_->service().store().jobs_by_state()["available"], 0);
  }
  std::unique_ptr<TestService> svc_;
  std::unique_ptr<Http> ana_;
};

TEST_P(BadInputTest, OversizedFilesAndTooManyFilesAreRefused) {
  const auto& lim = svc_->config().uploads;
  refused(ana_->submit({{"patrat.c", std::string(lim.max_file_bytes + 1, 'x')}}), 413, "at most");
  // Each file under its limit, together just over theirs (and under the request's).
  std::vector<std::pair<std::string, std::string>> half;
  for (int i = 0; i < 4; ++i)
    half.push_back({"f" + std::to_string(i) + ".c", std::string(lim.max_file_bytes - 10, 'x')});
  half.push_back({"g.c", std::string(100 << 10, 'x')});
  refused(ana_->submit(half), 413, "together");
  std::vector<std::pair<std::string, std::string>> many;
  for (size_t i = 0; i <= lim.max_files; ++i) many.push_back({"f" + std::to_string(i) + ".h", "x"});
  many.push_back({"patrat.c", "int main(){}"});
  refused(ana_->submit(many), 422, "files");
  // Past the request limit itself: the server's own 413, as JSON all the same.
  refused(ana_->submit({{"patrat.c", std::string(lim.max_total_bytes + (1 << 20), 'x')}}), 413);
}

TEST_P(BadInputTest, FileNamesWithPathsNulOrControlCharactersAreRefused) {
  // What the runner refuses (common/file_names.h), refused in words that say what to rename.
  for (const std::string& name : std::vector<std::string>{
           "../patrat.c", "a/patrat.c", "..", ".", std::string("pat\0rat.c", 9), "pat\x01rat.c",
           "pat\nrat.c", "pat\x7frat.c", ".hidden.c", "C:\\x\\patrat.c", "pat\xffrat.c",
           std::string(254, 'a') + ".c"})
    // A NUL or a line break ends the multipart header: that part has no file name at all.
    refused(ana_->submit({{name, "int main(){}"}}), 422,
            name.find_first_of(std::string("\n\0", 2)) == std::string::npos ? "rename" : "");
  refused(ana_->submit({{"patrat.exe", "MZ"}}), 422, "compiled");
  refused(ana_->submit({{"scena.wrl", "#VRML V2.0 utf8\n"}}), 422, "VRML");
  refused(ana_->submit({{"patrat.c", "a"}, {"patrat.c", "b"}}), 422, "duplicate");
  refused(ana_->submit({}), 422, "no files");
}

// Names from Windows lab machines are the student's own: taken as they are and shown back so,
// markup in them kept as text; only the longest name the runner takes (255 bytes) is just in.
TEST_P(BadInputTest, WindowsFileNamesAreTakenAsTheStudentWroteThem) {
  const std::vector<std::string> names = {"lab 2 pătrat.c",
                                          "PATRAT.H",
                                          "Tema1 (1).h",
                                          "-o.h",
                                          "\xc8\x99i \xc5\x9f \xc8\x9b \xc5\xa3 \xc3\xae\xc3\xa2.h",
                                          "<script>alert(1)<script>.h",
                                          std::string(253, 'b') + ".h"};
  std::vector<std::pair<std::string, std::string>> files;
  for (const std::string& n : names)
    files.push_back({n, n == names[0] ? read_source(kReference) : "/* */\n"});
  auto r = ana_->submit(files);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string at = json::parse(r->body)["location"].get<std::string>();
  const json s = ana_->get_json(at);
  std::set<std::string> kept;
  for (const json& f : s["files"]) kept.insert(f["name"].get<std::string>());
  EXPECT_EQ(kept, std::set<std::string>(names.begin(), names.end()));
  // Its file, by its name in the address (percent-encoded, as the pages ask for it).
  auto src = ana_->get(at + "/source/lab%202%20p%C4%83trat.c");
  ASSERT_TRUE(src);
  EXPECT_EQ(src->status, 200);
  EXPECT_EQ(src->body, read_source(kReference));
  // In a zip too, its folder flattened.
  auto z = ana_->submit(
      {{"lab2.zip", zip_of({{"Laborator 2/P\xc4\x82TRAT.C", read_source(kReference)}})}});
  ASSERT_EQ(z->status, 202) << z->body;
  const json zs = ana_->get_json(json::parse(z->body)["location"].get<std::string>());
  EXPECT_EQ(zs["files"][0]["name"], "P\xc4\x82TRAT.C");
}

TEST_P(BadInputTest, ArchivesAreUnpackedUnderTheSameRules) {
  refused(ana_->submit({{"lab.zip", zip_of({{"../../evil.c", "int main(){}"}})}}), 422);
  refused(ana_->submit({{"lab.zip", zip_of({{"lab/.x.c", "int main(){}"}})}}), 422);
  refused(ana_->submit({{"lab.zip", "PK\x03\x04 not really a zip"}}), 422);
  refused(ana_->submit(
              {{"lab.zip",
                zip_of({{"big.c", std::string(svc_->config().uploads.max_file_bytes + 1, 'a')}})}}),
          422, "larger than");
  refused(ana_->submit({{"patrat.c", zip_of({{"patrat.c", "int main(){}"}})}}), 422, "archive");
  // A good archive: its folder is flattened, the files are the submission.
  auto r = ana_->submit({{"lab2.zip", zip_of({{"lab2/patrat.c", read_source(kReference)}})}});
  ASSERT_EQ(r->status, 202) << r->body;
  const json s = ana_->get_json(json::parse(r->body)["location"].get<std::string>());
  EXPECT_EQ(s["files"][0]["name"], "patrat.c");
}

TEST_P(BadInputTest, WrongContentTypesAndBadJsonAreRefused) {
  refused(ana_->post_json("/api/v1/submissions", {{"assignment", "lab02/app1"}}), 415);
  Http anon(svc_->port());
  refused(anon.post_raw("/api/v1/login", "{\"username\": ", "application/json"), 400,
          "not valid JSON");
  refused(anon.post_raw("/api/v1/login", "[1, 2]", "application/json"), 400, "object");
  refused(
      anon.post_raw("/api/v1/login", "{\"username\": 5, \"password\": \"x\"}", "application/json"),
      400, "string");
  refused(anon.post_raw("/api/v1/login", "username=a", "text/plain"), 415);
  const std::string deep(2000, '[');
  refused(anon.post_raw("/api/v1/login", deep, "application/json"), 400, "deeper");
  // 10 MB of nesting: refused by size before anything parses it.
  refused(anon.post_raw("/api/v1/login", std::string(10 << 20, '['), "application/json"), 413);
  Http admin = svc_->admin();
  refused(
      admin.post_raw("/api/v1/users", "{\"a\":" + std::string(3000, '[') + "}", "application/json"),
      400, "deeper");
  EXPECT_EQ(anon.get("/healthz")->status, 200) << "still serving";
}

TEST_P(BadInputTest, UnknownAssignmentsAndCoursesAreNotFound) {
  refused(ana_->submit({{"patrat.c", "int main(){}"}}, "lab99/nothing"), 404);
  refused(ana_->submit({{"patrat.c", "int main(){}"}}, "../../etc"), 404);
  refused(ana_->post_parts("/api/v1/submissions", {{"files", "int main(){}", "patrat.c"}}), 400,
          "assignment");
}

namespace {
int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}
}  // namespace

TEST_P(BadInputTest, SlowClientsDoNotStopTheServerServingOthers) {
  // Four times as many trickling clients as the server has threads.
  std::vector<int> slow;
  for (int i = 0; i < 32; ++i) {
    const int fd = connect_to(svc_->port());
    ASSERT_GE(fd, 0);
    const std::string start = "GET /healthz HTTP/1.1\r\nHost: x\r\n";
    ASSERT_GT(::send(fd, start.data(), start.size(), MSG_NOSIGNAL), 0);
    slow.push_back(fd);
  }
  std::atomic<bool> stop{false};
  std::thread trickle([&] {
    while (!stop) {
      for (int fd : slow) ::send(fd, "X", 1, MSG_NOSIGNAL | MSG_DONTWAIT);
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
  });
  // Within the header time-out and a bit, a normal client is served.
  const Answer a = fresh_client_healthz();
  stop = true;
  trickle.join();
  EXPECT_EQ(a.status, 200) << "no answer";
  EXPECT_LT(a.seconds, 8.0) << "served only after " << a.seconds << " s";
  int closed = 0;
  for (int fd : slow) {
    char b;
    closed += ::recv(fd, &b, 1, MSG_DONTWAIT) == 0;
    ::close(fd);
  }
  EXPECT_GT(closed, 0) << "slow clients are dropped";
}

// A deadline's burst of connections waits in the kernel's listen queue for the accepting thread.
// cpp-httplib's default queue of 5 overflowed while the cores graded: the kernel dropped the
// connection attempts (TcpExtListenOverflows) and each client waited a second for its SYN to be
// sent again (POST and poll maxima of ~1.03 s in bench_server).
TEST_P(BadInputTest, ABurstOfConnectionsFindsRoomInTheListenQueue) {
  int listening = -1;
  DIR* d = ::opendir("/proc/self/fd");
  ASSERT_NE(d, nullptr);
  while (dirent* e = ::readdir(d)) {
    const int fd = std::atoi(e->d_name);
    int accepting = 0;
    socklen_t n = sizeof accepting;
    sockaddr_in a{};
    socklen_t an = sizeof a;
    if (fd > 2 && ::getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &accepting, &n) == 0 && accepting &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &an) == 0 && a.sin_family == AF_INET &&
        ntohs(a.sin_port) == svc_->port())
      listening = fd;
  }
  ::closedir(d);
  ASSERT_GE(listening, 0) << "no listening socket on port " << svc_->port();
  tcp_info info{};
  socklen_t n = sizeof info;
  ASSERT_EQ(::getsockopt(listening, IPPROTO_TCP, TCP_INFO, &info, &n), 0);
  // For a listening socket the kernel reports its queue's capacity in tcpi_sacked.
  EXPECT_GE(info.tcpi_sacked, 512u);
}

// cpp-httplib gives a connection a thread for as long as it is kept alive. A browser's page asks
// about a waiting submission every 2 s: with connections kept alive 5 s, the first pages to come
// held every thread for as long as they polled, and everyone else waited for them to stop.
TEST_P(BadInputTest, PagesPollingOverKeptAliveConnectionsLeaveThreadsForOthers) {
  std::atomic<bool> stop{false};
  std::vector<std::thread> pages;
  for (int i = 0; i < 12; ++i)  // the server has 8 threads
    pages.emplace_back([&] {
      httplib::Client c("127.0.0.1", svc_->port());
      c.set_keep_alive(true);
      while (!stop) {
        c.Get("/healthz");
        for (int k = 0; k < 15 && !stop; ++k)
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // every page has its connection
  const Answer a = fresh_client_healthz();
  stop = true;
  for (std::thread& t : pages) t.join();
  EXPECT_EQ(a.status, 200) << "no answer";
  EXPECT_LT(a.seconds, 4.0) << "served only after " << a.seconds << " s";
}

TEST_P(BadInputTest, AFloodFromOneTokenIs429AndOthersAreServed) {
  svc_.reset();
  svc_ = std::make_unique<TestService>(GetParam(), 0, [](server::Config& c) {
    c.requests_per_second = 5;
    c.request_burst = 20;
  });
  Http flood = svc_->user("ana"), calm = svc_->user("bob");
  int limited = 0;
  std::string retry;
  for (int i = 0; i < 60; ++i) {
    auto r = flood.get("/api/v1/me");
    if (r && r->status == 429) {
      ++limited;
      retry = r->get_header_value("Retry-After");
      EXPECT_EQ(json::parse(r->body)["error"]["code"], "rate_limited");
    }
  }
  EXPECT_GT(limited, 30);
  EXPECT_FALSE(retry.empty());
  EXPECT_EQ(calm.get("/api/v1/me")->status, 200) << "another token is served";
}

INSTANTIATE_TEST_SUITE_P(Backends, BadInputTest, ::testing::Values("sqlite", "postgresql"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace glgrade::test
