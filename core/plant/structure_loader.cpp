#include "core/plant/structure_loader.hpp"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

namespace avcosim::plant {

namespace {

constexpr const char* kExtensionElement = "avcosim:structure";

class Reader {
public:
    explicit Reader(const std::filesystem::path& file) : file_(file.string()) {}

    [[noreturn]] void fail(const std::string& message) const { throw StructureError(file_ + ": " + message); }

    std::string readText() const {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file_, ec)) fail("no such URDF file");
        std::ifstream in(file_, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        if (!in) fail("cannot read the file");
        return text.str();
    }

    // Unknown attributes are errors: a misspelt "stifness" must not silently fall back.
    void requireOnlyAttributes(const tinyxml2::XMLElement& e, std::initializer_list<std::string_view> allowed) const {
        for (auto* a = e.FirstAttribute(); a; a = a->Next()) {
            bool known = false;
            for (auto name : allowed) known = known || name == a->Name();
            if (!known) fail(where(e) + " has an unknown attribute '" + a->Name() + "'");
        }
    }

    std::string text(const tinyxml2::XMLElement& e, const char* name) const {
        const char* value = e.Attribute(name);
        if (!value || !*value) fail(where(e) + " needs a " + name + "=\"...\" attribute");
        return value;
    }

    double number(const tinyxml2::XMLElement& e, const char* name) const {
        if (!e.Attribute(name)) fail(where(e) + " needs a " + name + "=\"...\" attribute");
        return numberOr(e, name, 0.0);
    }

    double numberOr(const tinyxml2::XMLElement& e, const char* name, double fallback) const {
        if (!e.Attribute(name)) return fallback;
        double value = 0.0;
        if (e.QueryDoubleAttribute(name, &value) != tinyxml2::XML_SUCCESS || !std::isfinite(value))
            fail(where(e) + ": " + name + "=\"" + e.Attribute(name) + "\" is not a finite number");
        return value;
    }

    static std::string where(const tinyxml2::XMLElement& e) {
        // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "<" + std::string(...).
        std::string text = "<";
        text += e.Name();
        text += "> on line ";
        text += std::to_string(e.GetLineNum());
        return text;
    }

private:
    std::string file_;
};

// urdfdom rejects an <inertial> without <mass> with a generic error; checking first names the link.
void requireMassInEveryInertial(const Reader& reader, const tinyxml2::XMLElement& robot) {
    for (auto* link = robot.FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
        const auto* inertial = link->FirstChildElement("inertial");
        const auto* mass = inertial ? inertial->FirstChildElement("mass") : nullptr;
        if (inertial && (!mass || !mass->Attribute("value")))
            reader.fail(Reader::where(*link) + " '" + reader.text(*link, "name") + "' has an <inertial> without <mass value=\"...\"/>");
        if (mass) reader.number(*mass, "value");  // a readable number, before urdfdom sees it
    }
}

// Carts are the links other than the ground, in the file's order (which fixes x1, x2, ...).
void readStandardPart(const Reader& reader, const std::string& text, const tinyxml2::XMLElement& robot, Structure& s) {
    const auto model = urdf::parseURDF(text);
    if (!model || !model->getRoot()) reader.fail("not a valid URDF (urdfdom rejected it; its reason is on stderr)");
    const auto& root = model->getRoot()->name;
    if (s.ground.empty()) s.ground = root;
    if (root != s.ground) reader.fail("the ground '" + s.ground + "' is not the URDF's root link '" + root + "'");
    s.name = model->getName();
    const urdf::Vector3* commonAxis = nullptr;
    for (auto* element = robot.FirstChildElement("link"); element; element = element->NextSiblingElement("link")) {
        const std::string name = reader.text(*element, "name");
        if (name == s.ground) continue;
        const auto link = model->getLink(name);
        if (!link->inertial) reader.fail("link '" + name + "' has no <inertial><mass value=\"...\"/>: every cart needs a mass");
        const auto& joint = link->parent_joint;
        if (!joint || joint->type != urdf::Joint::PRISMATIC || joint->parent_link_name != s.ground)
            reader.fail("cart '" + name + "' must hang on a prismatic joint whose parent is the ground '" + s.ground + "'");
        // One-dimensional model: every cart slides along the same axis.
        const auto& axis = joint->axis;
        if (commonAxis && (axis.x != commonAxis->x || axis.y != commonAxis->y || axis.z != commonAxis->z))
            reader.fail("joint '" + joint->name + "' slides along another axis than the other carts");
        commonAxis = &axis;
        s.carts.push_back(Cart{name, link->inertial->mass});
    }
}

void readExtension(const Reader& reader, const tinyxml2::XMLElement& extension, Structure& s) {
    bool haveActuator = false, haveDisturbance = false;
    for (auto* e = extension.FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view kind = e->Name();
        if (kind == "spring") {
            reader.requireOnlyAttributes(*e, {"from", "to", "k", "b", "cubic"});
            s.springs.push_back(Spring{reader.text(*e, "from"), reader.text(*e, "to"), reader.number(*e, "k"),
                                       reader.number(*e, "b"), reader.numberOr(*e, "cubic", 0.0)});
        } else if (kind == "actuator") {
            if (haveActuator) reader.fail(Reader::where(*e) + ": only one actuator is supported");
            reader.requireOnlyAttributes(*e, {"cart", "gain", "pole", "saturation"});
            s.actuator = Actuator{reader.text(*e, "cart"), reader.number(*e, "gain"), reader.number(*e, "pole"),
                                  reader.numberOr(*e, "saturation", s.actuator.saturation)};
            haveActuator = true;
        } else if (kind == "disturbance") {
            if (haveDisturbance) reader.fail(Reader::where(*e) + ": only one disturbance input is supported");
            reader.requireOnlyAttributes(*e, {"cart"});
            s.disturbanceCart = reader.text(*e, "cart");
            haveDisturbance = true;
        } else if (kind == "accelerometer") {
            reader.requireOnlyAttributes(*e, {"name", "cart"});
            s.accelerometers.push_back(Accelerometer{reader.text(*e, "name"), reader.text(*e, "cart")});
        } else {
            reader.fail(Reader::where(*e) + " is not part of " + kExtensionElement +
                        " (expected spring, actuator, disturbance, accelerometer)");
        }
    }
    if (!haveActuator) reader.fail(std::string(kExtensionElement) + " has no <actuator>");
    if (!haveDisturbance) reader.fail(std::string(kExtensionElement) + " has no <disturbance>");
}

}  // namespace

Structure loadStructure(const std::filesystem::path& urdf) {
    const Reader reader(urdf);
    const auto text = reader.readText();

    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
        reader.fail(std::string("malformed XML: ") + doc.ErrorStr());
    const auto* robot = doc.RootElement();
    if (!robot || std::string_view(robot->Name()) != "robot") reader.fail("the root element is not <robot>");
    const auto* extension = robot->FirstChildElement(kExtensionElement);
    if (!extension)
        reader.fail(std::string("no <") + kExtensionElement + "> element: springs, actuator and disturbance are undefined");
    reader.requireOnlyAttributes(*extension, {"ground"});

    Structure s;
    if (extension->Attribute("ground")) s.ground = reader.text(*extension, "ground");
    requireMassInEveryInertial(reader, *robot);
    readStandardPart(reader, text, *robot, s);
    readExtension(reader, *extension, s);
    try {
        s.validate();
    } catch (const std::invalid_argument& e) {
        reader.fail(e.what());
    }
    return s;
}

}  // namespace avcosim::plant
