#include "def_reader.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include "coast/error.h"

namespace coast::gencase {

using tinyxml2::XMLElement;

std::string DefReader::path(const XMLElement* e) {
    std::string p;
    for (const tinyxml2::XMLNode* n = e; n && n->ToElement(); n = n->Parent())
        p = std::string(n->ToElement()->Name()) + (p.empty() ? "" : "." + p);
    return p;
}

void DefReader::fail(const XMLElement* e, const std::string& what) const {
    throw FormatError(file_, e ? "<" + std::string(e->Name()) + "> (" + path(e) + ")" : "", what, -1,
                      e ? e->GetLineNum() : -1);
}

void DefReader::warn(const XMLElement* e, const std::string& what) {
    std::string w = file_;
    if (e) w += ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
    w += ": " + what;
    // A command run many times (a list of trees) warns once, with how often.
    for (size_t i = 0; i < warningTexts_.size(); ++i)
        if (warningTexts_[i] == w) {
            warnings_[i] = w + " (" + std::to_string(++warningCounts_[i]) + " times)";
            return;
        }
    warningTexts_.push_back(w);
    warningCounts_.push_back(1);
    warnings_.push_back(w);
}

void DefReader::warnUnsupported(const XMLElement* e) {
    if (!unsupportedAsWarnings_)
        fail(e, "this element is not supported by gencase (-unsupported:warn builds the case without it)");
    warn(e, "not supported yet; left out (-unsupported:warn)");
}

void DefReader::onlyAttributes(const XMLElement* e, std::initializer_list<const char*> known) const {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        const std::string n = a->Name();
        bool ok = n == "comment" || n == "units_comment";
        for (const char* k : known) ok = ok || n == k;
        if (!ok) fail(e, "attribute '" + n + "' is not understood here");
    }
}

const XMLElement* DefReader::child(const XMLElement* e, const char* name) {
    return e ? e->FirstChildElement(name) : nullptr;
}

const XMLElement* DefReader::requireChild(const XMLElement* e, const char* name) const {
    const XMLElement* c = child(e, name);
    if (!c)
        throw FormatError(file_, path(e) + "." + name,
                          "Cannot find the element '" + path(e) + "." + name + "'", -1, e ? e->GetLineNum() : -1);
    return c;
}

double DefReader::parseNumber(const XMLElement* e, const std::string& what, const std::string& raw) const {
    std::string s = raw;
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t b = 0;
    while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    s = s.substr(b);
    if (!s.empty() && s[0] == '#') {
        std::string ex = s.substr(1);
        if (!ex.empty() && ex.back() == '#') ex.pop_back();
        try {
            return evaluateExpression(ex, vars_);
        } catch (const std::runtime_error& err) {
            fail(e, what + ": " + err.what());
        }
    }
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0') fail(e, what + ": expected a number, got '" + raw + "'");
    return v;
}

double DefReader::number(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) fail(e, std::string("Attribute '") + attr + "' is missing");
    return parseNumber(e, std::string("attribute '") + attr + "'", v);
}

double DefReader::numberOr(const XMLElement* e, const char* attr, double fallback) const {
    return e->Attribute(attr) ? number(e, attr) : fallback;
}

long long DefReader::integer(const XMLElement* e, const char* attr) const {
    double v = number(e, attr);
    if (v != static_cast<double>(static_cast<long long>(v)))
        fail(e, std::string("attribute '") + attr + "': expected an integer");
    return static_cast<long long>(v);
}

bool DefReader::boolean(const XMLElement* e, const char* attr, bool fallback) const {
    const char* v = e->Attribute(attr);
    if (!v) return fallback;
    std::string s = Variables::lower(v);
    if (s == "true" || s == "1") return true;
    if (s == "false" || s == "0") return false;
    fail(e, std::string("attribute '") + attr + "': expected true or false, got '" + v + "'");
}

std::string DefReader::text(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) fail(e, std::string("Attribute '") + attr + "' is missing");
    return v;
}

Double3 DefReader::xyz(const XMLElement* e, bool optional, double fallback) const {
    Double3 r{};
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) r[a] = optional ? numberOr(e, names[a], fallback) : number(e, names[a]);
    return r;
}

}  // namespace coast::gencase
