#pragma once
// CPU time the calling thread itself has used (CLOCK_THREAD_CPUTIME_ID), in milliseconds.
// Tests that must show "this work does not block the GUI thread" or "this is fast" measure it
// instead of wall time: a loaded machine delays a thread (wall time grows with the load) but does
// not make it use more CPU, so such a bound fails only on a real blocking call or slow code, never
// on scheduler noise (issue 10, section 6). Wall-time figures belong in bench/ and
// docs/performance.md.
#include <time.h>

namespace loft::testsupport {

class ThreadCpuClock {
public:
    ThreadCpuClock() { restart(); }
    void restart() { start_ = now(); }
    double elapsedMs() const { return now() - start_; }

private:
    static double now()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
    }
    double start_ = 0;
};

} // namespace loft::testsupport
