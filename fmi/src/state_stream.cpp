// StateWriter/StateReader (declared in unit.hpp): a flat byte stream, read back in write order.
#include <cmath>
#include <cstring>
#include <string>

#include "fmi/unit.hpp"

namespace avcosim::fmi {

void StateWriter::bytes(const void* data, std::size_t n) {
    const char* first = static_cast<const char*>(data);
    buffer.insert(buffer.end(), first, first + n);
}

void StateWriter::doubles(const std::vector<double>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(double));
}

void StateWriter::text(const std::string& s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
}

void StateReader::bytes(void* data, std::size_t n) {
    if (n > size_ - pos_)
        throw UnitError("FMU state is truncated: " + std::to_string(n) + " bytes wanted at offset " +
                        std::to_string(pos_) + " of " + std::to_string(size_));
    if (n == 0) return;  // data may be null then (an empty vector's), which memcpy does not allow
    std::memcpy(data, data_ + pos_, n);
    pos_ += n;
}

namespace {
// A length read from the stream must fit in what is left, so bad bytes never cause a huge allocation.
std::size_t checkedLength(std::uint64_t n, std::size_t elementSize, std::size_t remaining) {
    if (n > remaining / elementSize)
        throw UnitError("FMU state is corrupt: a length of " + std::to_string(n) + " exceeds the " +
                        std::to_string(remaining) + " bytes left");
    return static_cast<std::size_t>(n);
}
}  // namespace

void StateReader::value(double& v) {
    const std::size_t at = pos_;
    bytes(&v, sizeof v);
    if (!std::isfinite(v))
        throw UnitError("FMU state is corrupt: a value at offset " + std::to_string(at) + " is not finite");
}

void StateReader::value(bool& v) {
    static_assert(sizeof(bool) == 1, "StateWriter::value writes a bool as one byte");
    std::uint8_t byte = 0;
    bytes(&byte, sizeof byte);
    if (byte > 1)
        throw UnitError("FMU state is corrupt: a flag at offset " + std::to_string(pos_ - 1) + " is " +
                        std::to_string(byte) + ", not 0 or 1");
    v = byte != 0;
}

void StateReader::doubles(std::vector<double>& v) {
    std::uint64_t n = 0;
    value(n);
    v.resize(checkedLength(n, sizeof(double), size_ - pos_));
    const std::size_t at = pos_;
    bytes(v.data(), v.size() * sizeof(double));
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            throw UnitError("FMU state is corrupt: value " + std::to_string(i) + " of the array at offset " +
                            std::to_string(at) + " is not finite");
}

void StateReader::text(std::string& s) {
    std::uint64_t n = 0;
    value(n);
    s.resize(checkedLength(n, 1, size_ - pos_));
    bytes(s.data(), s.size());
}

}  // namespace avcosim::fmi
