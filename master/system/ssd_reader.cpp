#include "master/system/ssd_reader.hpp"

#include "master/system/ssd_error.hpp"

#include <tinyxml2.h>

#include <string>
#include <string_view>

namespace avcosim::master {

namespace {

using tinyxml2::XMLElement;

std::string_view localName(const XMLElement& e) {
    const std::string_view full = e.Name();
    const auto colon = full.find(':');
    return colon == std::string_view::npos ? full : full.substr(colon + 1);
}

const XMLElement* child(const XMLElement& parent, std::string_view name) {
    for (auto* c = parent.FirstChildElement(); c; c = c->NextSiblingElement())
        if (localName(*c) == name) return c;
    return nullptr;
}

template <typename F>
void forEachChild(const XMLElement* parent, std::string_view name, F&& f) {
    if (!parent) return;
    for (auto* c = parent->FirstChildElement(); c; c = c->NextSiblingElement())
        if (localName(*c) == name) f(*c);
}

// Reading context of one file: every error names the file and the line.
class Reader {
public:
    explicit Reader(std::filesystem::path file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const XMLElement* at, const std::string& what) const {
        std::string where = file_.string();
        if (at) where += ":" + std::to_string(at->GetLineNum());
        throw SsdError(where + ": " + what);
    }

    void load(tinyxml2::XMLDocument& doc) const {
        if (!std::filesystem::exists(file_)) throw SsdError(file_.string() + ": file not found");
        if (doc.LoadFile(file_.c_str()) != tinyxml2::XML_SUCCESS)
            throw SsdError(file_.string() + ": malformed XML: " + doc.ErrorStr());
    }

    std::string required(const XMLElement& e, const char* attribute) const {
        const char* v = e.Attribute(attribute);
        if (!v || !*v) fail(&e, "<" + std::string(e.Name()) + "> has no '" + attribute + "' attribute");
        return v;
    }

    double number(const XMLElement& e, const char* attribute) const {
        const std::string text = required(e, attribute);
        try {
            std::size_t used = 0;
            const double v = std::stod(text, &used);
            if (used == text.size()) return v;
        } catch (const std::exception&) {
        }
        fail(&e, std::string("attribute '") + attribute + "' is not a number: '" + text + "'");
    }

    std::optional<SsdType> typeOf(const XMLElement& holder) const {
        for (auto* c = holder.FirstChildElement(); c; c = c->NextSiblingElement()) {
            const auto n = localName(*c);
            if (n == "Real") return SsdType::Real;
            if (n == "Integer") return SsdType::Integer;
            if (n == "Boolean") return SsdType::Boolean;
            if (n == "String") return SsdType::String;
            if (n == "Enumeration") return SsdType::Enumeration;
        }
        return std::nullopt;
    }

    ConnectorKind kind(const XMLElement& e) const {
        const std::string k = required(e, "kind");
        if (k == "input") return ConnectorKind::Input;
        if (k == "output") return ConnectorKind::Output;
        if (k == "parameter") return ConnectorKind::Parameter;
        if (k == "calculatedParameter") return ConnectorKind::CalculatedParameter;
        if (k == "inout") return ConnectorKind::Inout;
        fail(&e, "connector kind '" + k + "' is not one of input, output, parameter, calculatedParameter, inout");
    }

    // <ssv:ParameterSet><ssv:Parameters><ssv:Parameter name=".."><ssv:Real value=".."/>...
    void parameterSet(const XMLElement& set, std::vector<SsdParameter>& out) const {
        if (localName(set) != "ParameterSet") fail(&set, "expected <ssv:ParameterSet>");
        forEachChild(child(set, "Parameters"), "Parameter", [&](const XMLElement& p) {
            SsdParameter parameter;
            parameter.name = required(p, "name");
            const auto type = typeOf(p);
            if (!type) fail(&p, "parameter '" + parameter.name + "' has no Real/Integer/Boolean/String/Enumeration value");
            parameter.type = *type;
            const XMLElement* valueElement = child(p, ssdTypeName(*type));
            parameter.value = required(*valueElement, "value");
            out.push_back(std::move(parameter));
        });
    }

    // Inline <ssd:ParameterValues> or a referenced .ssv file (relative to this file's folder).
    void parameterBindings(const XMLElement* bindings, std::vector<SsdParameter>& out) const {
        forEachChild(bindings, "ParameterBinding", [&](const XMLElement& binding) {
            if (const char* source = binding.Attribute("source")) {
                const Reader ssv(file_.parent_path() / source);
                tinyxml2::XMLDocument doc;
                ssv.load(doc);
                ssv.parameterSet(*doc.RootElement(), out);
                return;
            }
            const XMLElement* values = child(binding, "ParameterValues");
            if (!values) fail(&binding, "<ParameterBinding> has neither a source nor <ParameterValues>");
            const XMLElement* set = child(*values, "ParameterSet");
            if (!set) fail(values, "<ParameterValues> holds no <ssv:ParameterSet>");
            parameterSet(*set, out);
        });
    }

    SsdComponent component(const XMLElement& e) const {
        SsdComponent c;
        c.name = required(e, "name");
        c.source = required(e, "source");
        forEachChild(child(e, "Connectors"), "Connector", [&](const XMLElement& k) {
            c.connectors.push_back({required(k, "name"), kind(k), typeOf(k)});
        });
        parameterBindings(child(e, "ParameterBindings"), c.parameters);
        return c;
    }

    SsdConnection connection(const XMLElement& e) const {
        if (!e.Attribute("startElement") || !e.Attribute("endElement"))
            fail(&e, "connection to a connector of the system itself is not supported: "
                     "give startElement and endElement");
        return {required(e, "startElement"), required(e, "startConnector"), required(e, "endElement"),
                required(e, "endConnector")};
    }

    // System-level bindings name variables as "<component>.<variable>".
    void assignSystemParameters(const XMLElement& system, SystemDescription& d) const {
        std::vector<SsdParameter> systemParameters;
        parameterBindings(child(system, "ParameterBindings"), systemParameters);
        for (auto& p : systemParameters) {
            const auto dot = p.name.find('.');
            SsdComponent* target = nullptr;
            if (dot != std::string::npos)
                for (auto& c : d.components)
                    if (c.name == p.name.substr(0, dot)) target = &c;
            if (!target)
                fail(&system, "system parameter '" + p.name + "' does not start with a component name and '.'");
            p.name.erase(0, dot + 1);
            target->parameters.push_back(std::move(p));
        }
    }

    SystemDescription read() const {
        tinyxml2::XMLDocument doc;
        load(doc);
        const XMLElement* root = doc.RootElement();
        if (!root || localName(*root) != "SystemStructureDescription")
            fail(root, "not an SSP System Structure Description (root element must be "
                       "ssd:SystemStructureDescription)");
        const XMLElement* system = child(*root, "System");
        if (!system) fail(root, "no <ssd:System> element");

        SystemDescription d;
        d.name = required(*system, "name");
        d.folder = std::filesystem::absolute(file_).parent_path();
        forEachChild(child(*system, "Elements"), "Component", [&](const XMLElement& e) {
            SsdComponent c = component(e);
            if (d.findComponent(c.name)) fail(&e, "two components are named '" + c.name + "'");
            d.components.push_back(std::move(c));
        });
        if (child(*system, "Elements") && child(*child(*system, "Elements"), "System"))
            fail(child(*system, "Elements"), "nested systems are not supported");
        if (d.components.empty()) fail(system, "the system has no components");
        forEachChild(child(*system, "Connections"), "Connection",
                     [&](const XMLElement& e) { d.connections.push_back(connection(e)); });
        assignSystemParameters(*system, d);
        if (const XMLElement* experiment = child(*root, "DefaultExperiment")) {
            if (experiment->Attribute("startTime")) d.defaultExperiment.startTime = number(*experiment, "startTime");
            if (experiment->Attribute("stopTime")) d.defaultExperiment.stopTime = number(*experiment, "stopTime");
        }
        return d;
    }

private:
    std::filesystem::path file_;
};

}  // namespace

SystemDescription readSystemDescription(const std::filesystem::path& ssdFile) {
    return Reader(ssdFile).read();
}

}  // namespace avcosim::master
