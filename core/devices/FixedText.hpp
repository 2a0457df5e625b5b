#pragma once
// A bounded, allocation-free text for status reasons on the control loop's path: the device
// interfaces report why a call was refused or why a device is in Error without touching the
// heap. Text that does not fit is cut (never overflows) and always stays NUL-terminated.
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace m3::devices {

template <std::size_t Capacity>
class FixedText {
    static_assert(Capacity >= 2, "room for one character and the terminator");

  public:
    FixedText() = default;
    explicit FixedText(std::string_view text) { assign(text); }

    void clear() {
        length_ = 0;
        data_[0] = '\0';
    }

    void assign(std::string_view text) {
        clear();
        append(text);
    }

    void append(std::string_view text) {
        const std::size_t room = Capacity - 1 - length_;
        const std::size_t n = text.size() < room ? text.size() : room;
        if (n > 0) std::memcpy(data_ + length_, text.data(), n);
        length_ += n;
        data_[length_] = '\0';
    }

    /// printf-style; cut at the capacity.
    [[gnu::format(printf, 2, 3)]] void format(const char* pattern, ...) {
        va_list args;
        va_start(args, pattern);
        const int written = std::vsnprintf(data_, Capacity, pattern, args);
        va_end(args);
        if (written < 0) {
            clear();
            return;
        }
        const auto size = static_cast<std::size_t>(written);
        length_ = size < Capacity ? size : Capacity - 1;
    }

    const char* c_str() const { return data_; }
    std::string_view view() const { return {data_, length_}; }
    std::size_t size() const { return length_; }
    bool empty() const { return length_ == 0; }
    static constexpr std::size_t capacity() { return Capacity - 1; }

    bool contains(std::string_view part) const {
        return view().find(part) != std::string_view::npos;
    }

  private:
    char data_[Capacity] = {};
    std::size_t length_ = 0;
};

/// The reason text every device call and status carries.
using Reason = FixedText<96>;

}  // namespace m3::devices
