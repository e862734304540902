// The service's configuration, parsed once at the boundary (main.cpp: flags, GLGRADE_* variables,
// --config FILE) into this struct and passed by const& to everything else.
#pragma once

#include <string>

#include "sandbox/upload.h"

namespace glgrade::server {

struct Config {
  // Where it listens; port 0 picks a free one (tests).
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string data_dir = "glgrade-data";  // SQLite database, work folders, reference cache
  std::string cache_dir;                  // reference renders ("" = data_dir/cache)
  std::string db;           // "" = SQLite in data_dir; postgresql://... for several machines
  std::string rubrics_dir;  // the course's built-in rubrics ("" = the source tree's rubrics/)
  std::string web_dir;      // static pages ("" = the source tree's server/web/)
  bool serve_api = true;    // false: a worker process only (`glgrade worker`)
  int workers = 2;          // grading threads in this process, each with a warm runner
  int slot_base = 0;        // first sandbox slot of this process (several on one machine)
  bool no_sandbox = false;  // only for a developer's own programs
  // Keep llvmpipe's compiled shaders in cache()/shaders, written by the built-in rubrics'
  // references and read by every run (sandbox::ShaderCache).
  bool no_shader_cache = false;
  int lease_seconds = 60;   // a job's lease; renewed every third of it while grading
  int max_attempts = 3;     // a job whose worker dies this many times fails
  int http_threads = 64;
  int token_hours = 12;
  int submit_burst = 5;              // submissions a student may make at once,
  double submit_every_seconds = 12;  // then one per this many seconds
  double requests_per_second = 50;   // per token
  int request_burst = 200;
  int header_timeout_seconds = 10;  // a client that has not sent its request by then is dropped
  sandbox::UploadLimits uploads{.max_files = 20,
                                .max_file_bytes = 1u << 20,
                                .max_total_bytes = 4u << 20,
                                .max_name_bytes = 128,
                                .max_depth = 3};
  std::string course = "sgc";  // the course made on first start, with every built-in assignment
  std::string course_title = "Sisteme grafice";
  std::string time_zone = "Europe/Bucharest";  // for the pages
  std::string admin_user = "admin";            // made on first start when there is no account
  std::string admin_password;                  // "" = a random one, printed
  bool quiet = false;                          // no start-up banner (tests)

  std::string cache() const { return cache_dir.empty() ? data_dir + "/cache" : cache_dir; }
};

}  // namespace glgrade::server
