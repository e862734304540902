// The SQLite back end's writers: they queue in the process instead of in SQLite's sleeping
// busy handler, so a writer waiting for its turn holds no connection a reader needs; those
// queued together are committed together, each in its own savepoint; a burst of writers on few
// connections all commit.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "db.h"
#include "service_fixture.h"

namespace glgrade::test {
namespace {

using server::Db;
using server::Tx;

// A writer inside its transaction (it inserted 1), holding the writers' turn until release().
class HeldWriter {
 public:
  explicit HeldWriter(Db& db)
      : thread_([this, &db] {
          db.transact([&](Tx& tx) {
            tx.exec("INSERT INTO t (n) VALUES (1)");
            std::unique_lock<std::mutex> lock(mu_);
            holding_ = true;
            cv_.notify_all();
            cv_.wait(lock, [&] { return release_; });
          });
        }) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return holding_; });
  }
  ~HeldWriter() {
    if (thread_.joinable()) release();
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      release_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  bool holding_ = false, release_ = false;
  std::thread thread_;  // last: it starts once the members it uses are made
};

class SqliteWriters : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("sqlite");
    db_ = server::open_sqlite(dir_ + "/t.db", 2);
    db_->exec("CREATE TABLE t (n INTEGER)");
  }
  void TearDown() override {
    db_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string dir_;
  std::unique_ptr<Db> db_;
};

TEST_F(SqliteWriters, AWriterWaitingForItsTurnLeavesTheOtherConnectionToReaders) {
  HeldWriter first(*db_);  // inserts 1
  // The second writer must wait for the first; before the writers queued in the process, it
  // waited holding the pool's second (and last) connection.
  std::thread second([&] { db_->exec("INSERT INTO t (n) VALUES (2)"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let it reach its wait
  auto read = std::async(std::launch::async,
                         [&] { return db_->query("SELECT COUNT(*) FROM t").at(0).i64(0); });
  // Before, the read waited for the second writer's busy timeout (5 s) to give the connection up.
  const bool answered = read.wait_for(std::chrono::seconds(3)) == std::future_status::ready;
  first.release();
  second.join();
  ASSERT_TRUE(answered) << "a read waited for the writers to finish";
  EXPECT_EQ(read.get(), 0) << "the read saw an uncommitted row";
  EXPECT_EQ(db_->query("SELECT COUNT(*) FROM t").at(0).i64(0), 2);
}

TEST_F(SqliteWriters, WritersQueuedTogetherCommitTogetherAndOneThatThrowsIsUndoneAlone) {
  HeldWriter first(*db_);  // inserts 1
  std::string thrown;
  std::thread a([&] { db_->exec("INSERT INTO t (n) VALUES (10)"); });
  std::thread b([&] {
    try {
      db_->transact([&](Tx& tx) {
        tx.exec("INSERT INTO t (n) VALUES (20)");
        throw std::runtime_error("the caller's own error");
      });
    } catch (const std::runtime_error& e) {
      thrown = e.what();
    }
  });
  std::thread c([&] { db_->exec("INSERT INTO t (n) VALUES (30)"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // all three queued
  first.release();
  for (std::thread* t : {&a, &b, &c}) t->join();
  EXPECT_EQ(thrown, "the caller's own error");
  std::vector<int64_t> rows;
  for (const auto& r : db_->query("SELECT n FROM t ORDER BY n")) rows.push_back(r.i64(0));
  EXPECT_EQ(rows, (std::vector<int64_t>{1, 10, 30}));
}

TEST_F(SqliteWriters, ABurstOfWritersOnTwoConnectionsAllCommit) {
  constexpr int kThreads = 16, kEach = 25;
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < kEach; ++k)
        db_->transact([&](Tx& tx) {
          tx.exec("INSERT INTO t (n) VALUES ($1)", {static_cast<int64_t>(i * kEach + k)});
        });
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(db_->query("SELECT COUNT(DISTINCT n) FROM t").at(0).i64(0), kThreads * kEach);
}

}  // namespace
}  // namespace glgrade::test
