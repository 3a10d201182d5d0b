// A .ssd (or .ssv) file that cannot be read or does not describe a runnable system.
#pragma once

#include <stdexcept>
#include <string>

namespace avcosim::master {

class SsdError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace avcosim::master
