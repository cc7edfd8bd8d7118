#pragma once
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "expression.h"
#include "lattice.h"

namespace coast::gencase {

// Reads attributes of the definition XML with GenCase's conventions (`#expr` values, `_name`
// elements disabled) and reports errors and warnings with file, line and element.
class DefReader {
public:
    explicit DefReader(std::string file) : file_(std::move(file)) {}

    const std::string& file() const { return file_; }
    Variables& variables() { return vars_; }
    const Variables& variables() const { return vars_; }

    [[noreturn]] void fail(const tinyxml2::XMLElement* e, const std::string& what) const;
    void warn(const tinyxml2::XMLElement* e, const std::string& what);
    // An element gencase does not implement: an error, or with -unsupported:warn a warning (left out).
    void warnUnsupported(const tinyxml2::XMLElement* e);
    void setUnsupportedAsWarnings(bool on) { unsupportedAsWarnings_ = on; }
    const std::vector<std::string>& warnings() const { return warnings_; }

    static bool disabled(const tinyxml2::XMLElement* e) { return e->Name()[0] == '_'; }
    // The first child of that name, or nullptr (a disabled one is named "_name", so it never matches).
    static const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e, const char* name);
    const tinyxml2::XMLElement* requireChild(const tinyxml2::XMLElement* e, const char* name) const;

    bool has(const tinyxml2::XMLElement* e, const char* attr) const { return e->Attribute(attr) != nullptr; }
    // Fails on an attribute outside `known` (comment and units_comment are always allowed).
    void onlyAttributes(const tinyxml2::XMLElement* e, std::initializer_list<const char*> known) const;
    double number(const tinyxml2::XMLElement* e, const char* attr) const;
    double numberOr(const tinyxml2::XMLElement* e, const char* attr, double fallback) const;
    long long integer(const tinyxml2::XMLElement* e, const char* attr) const;
    bool boolean(const tinyxml2::XMLElement* e, const char* attr, bool fallback) const;
    std::string text(const tinyxml2::XMLElement* e, const char* attr) const;
    // x, y, z attributes (each defaulting to `fallback` when absent and `optional`).
    Double3 xyz(const tinyxml2::XMLElement* e, bool optional = false, double fallback = 0) const;
    // A number given as text (an attribute value or element text), `#expr` allowed.
    double parseNumber(const tinyxml2::XMLElement* e, const std::string& what, const std::string& text) const;
    // Element path such as case.casedef.mkconfig.
    static std::string path(const tinyxml2::XMLElement* e);

private:
    std::string file_;
    Variables vars_;
    std::vector<std::string> warnings_;
    std::vector<std::string> warningTexts_;  // each warning once, as first given
    std::vector<int> warningCounts_;
    bool unsupportedAsWarnings_ = false;
};

}  // namespace coast::gencase
