// app/run_log: see the header. std::cout and std::cerr get a stream buffer
// that writes to their own buffer and to the log file; the log is unit
// buffered, so it is complete up to the last line even after a kill.
#include "app/run_log.hpp"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/error.hpp"
#include "io/provenance.hpp"

namespace tumble::app {
namespace {

class TeeBuffer : public std::streambuf {
 public:
  TeeBuffer(std::streambuf* screen, std::streambuf* log) : screen_(screen), log_(log) {}
  std::streambuf* screen() const { return screen_; }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    log_->sputc(static_cast<char>(c));
    return screen_->sputc(static_cast<char>(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    log_->sputn(s, n);
    return screen_->sputn(s, n);
  }
  int sync() override {
    log_->pubsync();
    return screen_->pubsync();
  }

 private:
  std::streambuf* screen_;
  std::streambuf* log_;
};

class RunLog {
 public:
  void open(const std::string& path) {
    close();
    file_ = std::make_unique<std::ofstream>(path, std::ios::app);
    if (!*file_) throw OutputError("cannot open the run log " + path);
    file_->setf(std::ios::unitbuf);
    out_ = std::make_unique<TeeBuffer>(std::cout.rdbuf(), file_->rdbuf());
    err_ = std::make_unique<TeeBuffer>(std::cerr.rdbuf(), file_->rdbuf());
    std::cout.rdbuf(out_.get());
    std::cerr.rdbuf(err_.get());
  }
  std::ostream* file() { return file_.get(); }
  void close() {
    if (!file_) return;
    *file_ << "# ended " << utc_now() << "\n";
    std::cout.rdbuf(out_->screen());
    std::cerr.rdbuf(err_->screen());
    out_.reset();
    err_.reset();
    file_.reset();
  }
  ~RunLog() { close(); }

 private:
  std::unique_ptr<std::ofstream> file_;
  std::unique_ptr<TeeBuffer> out_, err_;
};

RunLog& the_log() {
  static RunLog log;
  return log;
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

void stop_run_log() { the_log().close(); }

void start_run_log(const std::string& path, const std::string& backend) {
  RunLog& log = the_log();
  log.open(path);
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  const io::Provenance& p = io::provenance();
  std::ostream& f = *log.file();
  f << "# started " << utc_now() << "\n"
    << "# command: " << p.command_line << "\n"
    << "# version: " << p.version << "\n"
    << "# backend: " << backend << "\n"
    << "# host: " << host << "\n";
}

}  // namespace tumble::app
