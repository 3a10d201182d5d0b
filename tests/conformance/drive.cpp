#include "tests/conformance/drive.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace avcosim::conformance {

void require(Status status, const std::string& call, const TestedInstance& instance) {
    if (status == Status::ok || status == Status::warning) return;
    std::string text = call + " returned " + toString(status);
    const auto& lines = instance.messages();
    const std::size_t shown = std::min<std::size_t>(lines.size(), 6);
    for (std::size_t i = lines.size() - shown; i < lines.size(); ++i) text += "\n  " + lines[i];
    throw std::runtime_error(text);
}

namespace {

template <class T>
T parsed(const std::string& text, const std::string& name) {
    T value{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc{} || r.ptr != text.data() + text.size())
        throw std::invalid_argument("value '" + text + "' for '" + name + "' does not parse");
    return value;
}

}  // namespace

void setStart(TestedInstance& instance, const TestedDescription& md, const std::string& name, const std::string& value) {
    const TestedVariable* v = md.find(name);
    if (v == nullptr) throw std::invalid_argument("the FMU has no variable '" + name + "'");
    const unsigned vr[] = {v->valueReference};
    const std::string call = "set '" + name + "' = " + value;
    switch (v->kind) {
    case Kind::Float64: {
        const double x[] = {parsed<double>(value, name)};
        return require(instance.setFloat64(vr, 1, x), call, instance);
    }
    case Kind::Int32: {
        const int x[] = {parsed<int>(value, name)};
        return require(instance.setInt32(vr, 1, x), call, instance);
    }
    case Kind::Boolean: {
        if (value != "true" && value != "false" && value != "1" && value != "0")
            throw std::invalid_argument("value '" + value + "' for Boolean '" + name + "' is not true/false/1/0");
        const bool x[] = {value == "true" || value == "1"};
        return require(instance.setBoolean(vr, 1, x), call, instance);
    }
    case Kind::String: {
        const char* x[] = {value.c_str()};
        return require(instance.setString(vr, 1, x), call, instance);
    }
    }
}

void initialize(TestedInstance& instance, const TestedDescription& md, const Starts& starts) {
    for (const auto& [name, value] : starts) setStart(instance, md, name, value);
    require(instance.enterInitializationMode(md.startTime), "enter initialization mode", instance);
    require(instance.exitInitializationMode(), "exit initialization mode", instance);
}

void setInputs(TestedInstance& instance, const TestedDescription& md, int k, double amplitude) {
    int index = 0;
    for (const TestedVariable& v : md.variables) {
        if (v.causality != "input" || v.kind != Kind::Float64) continue;
        const double base = v.start ? std::stod(*v.start) : 0.0;
        const unsigned vr[] = {v.valueReference};
        const double value[] = {base + amplitude * 0.01 * (index + 1) * std::sin(0.7 * k + index)};
        require(instance.setFloat64(vr, 1, value), "set input '" + v.name + "'", instance);
        ++index;
    }
}

Trajectory outputs(TestedInstance& instance, const TestedDescription& md) {
    Trajectory values;
    for (const TestedVariable& v : md.variables) {
        if (v.causality != "output") continue;
        const unsigned vr[] = {v.valueReference};
        const std::string call = "get output '" + v.name + "'";
        if (v.kind == Kind::Float64) {
            double x[1];
            require(instance.getFloat64(vr, 1, x), call, instance);
            values.push_back(x[0]);
        } else if (v.kind == Kind::Int32) {
            int x[1];
            require(instance.getInt32(vr, 1, x), call, instance);
            values.push_back(x[0]);
        } else if (v.kind == Kind::Boolean) {
            bool x[1];
            require(instance.getBoolean(vr, 1, x), call, instance);
            values.push_back(x[0] ? 1.0 : 0.0);
        }
    }
    return values;
}

Trajectory run(TestedInstance& instance, const TestedDescription& md, int first, int count, double amplitude) {
    Trajectory trajectory;
    const double h = md.stepSize;
    for (int k = first; k < first + count; ++k) {
        setInputs(instance, md, k, amplitude);
        require(instance.doStep(md.startTime + k * h, h), "step " + std::to_string(k), instance);
        const Trajectory now = outputs(instance, md);
        trajectory.insert(trajectory.end(), now.begin(), now.end());
    }
    return trajectory;
}

namespace {
std::string exact(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}
}  // namespace

std::string firstDifference(const Trajectory& a, const Trajectory& b) {
    if (a.size() != b.size()) return "lengths differ: " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0)
            return "value " + std::to_string(i) + " differs: " + exact(a[i]) + " vs " + exact(b[i]);
    return {};
}

}  // namespace avcosim::conformance
