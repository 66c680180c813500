#pragma once
// A value read from the design's files once and kept until reset(): LiveAnalysis recomputes on
// every edit, and reading a motor file again each time would cost a file read and a parse per
// keystroke. The value is what `read` returned the first time get() ran after a reset, or T{}
// with error() holding the message of the InputError it threw.
#include "util/InputError.h"

#include <QString>

namespace loft::ui {

template <class T>
class ReadOnce {
public:
    template <class Read>
    const T& get(Read read)
    {
        if (!read_) {
            read_ = true;
            value_ = T{};
            error_.clear();
            try {
                value_ = read();
            } catch (const InputError& e) {
                error_ = QString::fromStdString(e.what());
            }
        }
        return value_;
    }
    // Why the last read failed; empty if it did not (or nothing was read since reset()).
    const QString& error() const { return error_; }
    void reset() { read_ = false; }

private:
    bool read_ = false;
    T value_{};
    QString error_;
};

} // namespace loft::ui
