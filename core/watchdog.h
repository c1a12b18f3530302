#pragma once
// A watchdog for runaway evaluation (`lucent run --timeout`): a thread that, unless disarmed in
// time, reports what was running and ends the process. GL work cannot be interrupted in the
// middle of a draw call, so it does not try to stop the evaluation: it removes the temporary
// files of unfinished atomic writes (no partial output is left) and calls _exit.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace lucent {

class Watchdog {
public:
    /// Describes what is running ("'rc' (ReferenceRaycaster) in process"); called on the
    /// watchdog's thread, so it must be thread-safe (Evaluator::activity() is).
    using Activity = std::function<std::string()>;

    /// After `seconds` (> 0), unless destroyed first: writes "<prefix>: error: timed out after
    /// <seconds> s (<flag>) while <activity>" to stderr, removes pending temporary files and
    /// ends the process with _exit(exitCode).
    Watchdog(double seconds, Activity activity, std::string prefix, std::string flag = "--timeout",
             int exitCode = 1);
    /// Disarms and joins.
    ~Watchdog();
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    /// The line the watchdog would print now (for tests).
    std::string message() const;

private:
    void run();

    double seconds_;
    Activity activity_;
    std::string prefix_;
    std::string flag_;
    int exitCode_;
    std::mutex mutex_;
    std::condition_variable cv_;
    bool disarmed_ = false;
    std::thread thread_;
};

}  // namespace lucent
