#include "core/watchdog.h"

#include <unistd.h>

#include <chrono>

#include "core/fileutil.h"
#include "core/strutil.h"

namespace lucent {

Watchdog::Watchdog(double seconds, Activity activity, std::string prefix, std::string flag, int exitCode)
    : seconds_(seconds), activity_(std::move(activity)), prefix_(std::move(prefix)), flag_(std::move(flag)),
      exitCode_(exitCode) {
    thread_ = std::thread([this] { run(); });
}

Watchdog::~Watchdog() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        disarmed_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
}

std::string Watchdog::message() const {
    std::string what = activity_ ? activity_() : std::string();
    if (what.empty()) what = "no processor was running";
    return prefix_ + ": error: timed out after " + formatDouble(seconds_) + " s (" + flag_ + ") while " + what +
           "\n";
}

void Watchdog::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds_);
    if (cv_.wait_until(lock, deadline, [this] { return disarmed_; })) return;
    lock.unlock();
    std::string line = message();
    // The main thread may be anywhere, even inside the GL driver: write directly, clean up what
    // an interrupted atomic write left, and leave without running destructors or atexit handlers.
    removePendingTemporaries();
    ssize_t ignored = ::write(STDERR_FILENO, line.data(), line.size());
    (void)ignored;
    ::_exit(exitCode_);
}

}  // namespace lucent
