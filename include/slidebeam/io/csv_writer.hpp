#pragma once
// The CSV results file of a run: rows are buffered and handed to the OS within
// `flush_interval` seconds (a flusher thread) and on every stop path (close), so a killed
// run loses at most that interval while a long run is not slowed by a write per row.
// Every write is checked: a full disk or an I/O error is an OutputError with the OS reason.
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "slidebeam/base/error.hpp"
#include "slidebeam/io/result_table.hpp"

namespace slidebeam::io {

/// Writing the results failed (disk full, I/O error, the file vanished): the message has
/// the path, the OS reason and how many rows reached the file.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
inline std::string os_reason(int err) { return err ? std::string(std::strerror(err)) : std::string("unknown I/O error"); }
}  // namespace detail

/// Throws InputError unless `path` can be written, without truncating or leaving behind
/// a file: the CLI checks its output before a run and creates the CSV only at the run's
/// first row, so a failure found during setup leaves an existing file untouched and
/// creates none. A directory, or the case file itself (`input`), is refused by name.
inline void require_writable(const std::string& path, const std::string& input = {}) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("output", "'" + path + "' is a directory, not a CSV file");
  if (!input.empty() && fs::exists(path, ec) && fs::equivalent(path, input, ec))
    throw InputError("output", "'" + path + "' is the case file itself; give another output file with -o");
  const bool existed = fs::exists(path, ec);
  std::FILE* probe = std::fopen(path.c_str(), "ab");
  if (!probe) throw InputError("output", "cannot write CSV file '" + path + "': " + detail::os_reason(errno));
  std::fclose(probe);
  if (!existed) std::remove(path.c_str());
}

class CsvWriter {
 public:
  explicit CsvWriter(const std::string& path, double flush_interval = 0.5) : path_(path), interval_(flush_interval) {
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) throw OutputError("cannot write CSV file '" + path + "': " + detail::os_reason(errno));
    // Rows may come seconds apart (an IDA interval, a slow static increment): a flusher
    // hands each one to the OS within the interval, whatever comes after it.
    flusher_ = std::thread([this] { flush_periodically(); });
  }
  ~CsvWriter() {
    stop_flusher();
    if (file_) std::fclose(file_);  // an error here is reported by close() on the normal paths
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void header(const std::vector<std::string>& columns) {
    std::lock_guard<std::mutex> lock(mutex_);
    line_.clear();
    for (std::size_t i = 0; i < columns.size(); ++i) (line_ += i ? "," : "") += columns[i];
    line_ += '\n';
    write_line();
    flush_locked();  // the header at once: a reader of a running job sees the columns
  }
  void row(const std::vector<double>& values) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (deferred_error_) fail(deferred_error_);
    line_.clear();
    for (std::size_t i = 0; i < values.size(); ++i) (line_ += i ? "," : "") += format_number(values[i]);
    line_ += '\n';
    write_line();
    ++rows_;
  }
  /// Hands every buffered row to the OS; throws OutputError if the OS refuses.
  void flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    flush_locked();
  }
  /// Flushes and closes the file (every stop path calls it); throws OutputError on failure.
  void close() {
    stop_flusher();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!file_) return;
    if (deferred_error_) fail(deferred_error_);
    flush_locked();
    std::FILE* f = file_;
    file_ = nullptr;
    errno = 0;
    if (std::fclose(f) != 0) fail(errno);
  }
  std::size_t rows() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return rows_;
  }
  const std::string& path() const { return path_; }

 private:
  void write_line() {
    if (!file_) return;
    errno = 0;
    if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size()) fail(errno);
  }
  void flush_locked() {
    if (!file_) return;
    errno = 0;
    if (std::fflush(file_) != 0 || std::ferror(file_)) fail(errno);
    rows_flushed_ = rows_;
  }
  void flush_periodically() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_) {
      wake_.wait_for(lock, std::chrono::duration<double>(interval_));
      if (stop_ || !file_ || deferred_error_ || rows_flushed_ == rows_) continue;
      errno = 0;
      if (std::fflush(file_) != 0 || std::ferror(file_))
        deferred_error_ = errno ? errno : EIO;  // reported by the next row() or close()
      else
        rows_flushed_ = rows_;
    }
  }
  void stop_flusher() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (flusher_.joinable()) flusher_.join();
  }
  [[noreturn]] void fail(int err) {
    const std::string reason = detail::os_reason(err);
    if (file_) std::fclose(file_), file_ = nullptr;
    throw OutputError("cannot write CSV file '" + path_ + "': " + reason + "; " + std::to_string(rows_flushed_) + " of " +
                      std::to_string(rows_) + " rows reached the file");
  }

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string line_;
  double interval_;
  std::size_t rows_ = 0, rows_flushed_ = 0;
  int deferred_error_ = 0;
  bool stop_ = false;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::thread flusher_;
};

}  // namespace slidebeam::io
