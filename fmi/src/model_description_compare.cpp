#include <charconv>
#include <map>
#include <tinyxml2.h>

#include "fmi/model_description.hpp"

namespace avcosim::fmi {

namespace {

using Flat = std::map<std::string, std::string>;

std::string collapseSpace(std::string_view text) {
    std::string out;
    bool pendingSpace = false;
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            pendingSpace = !out.empty();
            continue;
        }
        if (pendingSpace) out += ' ';
        pendingSpace = false;
        out += c;
    }
    return out;
}

// "ScalarVariable[u]" or "Float64[u]" for named elements, "Unknown[3]" (FMI 2.0, by index) or
// "Output[3]" (FMI 3.0, by value reference) in ModelStructure, else "Tag#k".
std::string elementKey(const tinyxml2::XMLElement& e, std::map<std::string, int>& ordinals) {
    if (const char* name = e.Attribute("name")) return std::string(e.Name()) + "[" + name + "]";
    if (const char* index = e.Attribute("index")) return std::string(e.Name()) + "[" + index + "]";
    if (const char* vr = e.Attribute("valueReference")) return std::string(e.Name()) + "[" + vr + "]";
    return std::string(e.Name()) + "#" + std::to_string(ordinals[e.Name()]++);
}

void flatten(const tinyxml2::XMLElement& e, const std::string& path, Flat& out) {
    out[path] = "";  // the element itself, so a missing element without attributes is reported
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
        if (std::string_view(a->Name()) == "generationDateAndTime") continue;
        out[path + "@" + a->Name()] = collapseSpace(a->Value());
    }
    std::map<std::string, int> ordinals;
    for (const tinyxml2::XMLElement* child = e.FirstChildElement(); child != nullptr; child = child->NextSiblingElement())
        flatten(*child, path + "/" + elementKey(*child, ordinals), out);
}

Flat parse(std::string_view text, const char* which, std::vector<std::string>& problems) {
    tinyxml2::XMLDocument doc;
    Flat flat;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) {
        problems.push_back(std::string(which) + " model description is not well-formed XML: " +
                           (doc.ErrorStr() != nullptr ? doc.ErrorStr() : "no root element"));
        return flat;
    }
    flatten(*doc.RootElement(), doc.RootElement()->Name(), flat);
    return flat;
}

bool sameValue(const std::string& a, const std::string& b) {
    if (a == b) return true;
    double x = 0, y = 0;
    const auto rx = std::from_chars(a.data(), a.data() + a.size(), x);
    const auto ry = std::from_chars(b.data(), b.data() + b.size(), y);
    const bool numbers = rx.ec == std::errc{} && rx.ptr == a.data() + a.size() && ry.ec == std::errc{} &&
                         ry.ptr == b.data() + b.size();
    return numbers && x == y;
}

}  // namespace

std::vector<std::string> compareModelDescriptions(std::string_view checkedIn, std::string_view generated) {
    std::vector<std::string> differences;
    const Flat expected = parse(checkedIn, "checked-in", differences);
    const Flat actual = parse(generated, "generated", differences);
    if (!differences.empty()) return differences;
    for (const auto& [key, value] : expected) {
        const auto it = actual.find(key);
        if (it == actual.end())
            differences.push_back(key + ": only in the checked-in file ('" + value + "')");
        else if (!sameValue(value, it->second))
            differences.push_back(key + ": checked-in '" + value + "', generated '" + it->second + "'");
    }
    for (const auto& [key, value] : actual)
        if (expected.count(key) == 0) differences.push_back(key + ": only in the generated one ('" + value + "')");
    return differences;
}

}  // namespace avcosim::fmi
