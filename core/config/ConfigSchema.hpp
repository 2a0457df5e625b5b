#pragma once
// The one table of configuration fields: YAML key (unit in the name), kind, allowed range,
// whether it must be given, and how it maps onto Config. The loader reads by it and
// configToYaml writes by it, so the two cannot drift apart.
#include <array>
#include <string>
#include <variant>
#include <vector>

#include "core/config/Config.hpp"

namespace m3::config_schema {

enum class Bound { Inclusive, Exclusive };

/// Closed, open or half-open interval of allowed values.
struct Range {
    double lo = 0.0;
    Bound loBound = Bound::Inclusive;
    double hi = 0.0;
    Bound hiBound = Bound::Inclusive;

    bool contains(double value) const;
    /// e.g. "> 0 and ≤ 100"; an infinite bound is left out ("finite, ≥ 0", "any finite number").
    std::string describe() const;
};

enum class Presence {
    Required,  ///< must be in the file
    Optional,  ///< may be left out; then the default of Config.hpp holds
    Derived,   ///< may be left out; then the loader derives it from other fields
};

using Triples = std::array<Vec3, kCableCount>;
/// An ascending list of 1 .. kMaxListLength numbers (jog step sizes).
using NumberList = std::vector<double>;
inline constexpr std::size_t kMaxListLength = 8;

/// Get/set pair mapping one YAML value onto Config (conversions such as deg -> rad live here).
template <class T>
struct Access {
    T (*get)(const Config&);
    void (*set)(Config&, const T&);
};

struct FieldSpec {
    const char* key;
    std::variant<Access<double>, Access<Vec3>, Access<Triples>, Access<std::string>,
                 Access<NumberList>>
        access;
    Range range;  ///< of the number, or of every component; unused for text
    Presence presence = Presence::Required;
    bool wholeNumber = false;  ///< counts that must be integers
    /// For text: the only spellings allowed (empty: any name).
    std::vector<std::string> choices = {};
};

struct SectionSpec {
    /// "" for the top-level fields; a dotted path for a section inside another map
    /// ("devices.cable_drives" is the map cable_drives inside the map devices).
    const char* key;
    std::vector<FieldSpec> fields;
    /// Accepted in the file but not read into Config: another loader owns it (the simulated
    /// world's "plant" and the simulators' fault schedule "devices.faults", which the
    /// controller must never see). Its content is not checked here.
    bool opaque = false;
    /// For a section that may be left out as a whole but, once given, must be given whole (its
    /// Required fields then are): records in Config that it was given (sky.weather), and tells
    /// configToYaml whether to write it. Null for every other section.
    void (*markGiven)(Config&) = nullptr;
    bool (*given)(const Config&) = nullptr;
    /// Required unless all its fields may be left out (opaque sections never are).
    bool required() const;
};

/// The top-level fields first (key ""), then the sections in file order (the sections of one
/// parent map next to each other).
const std::vector<SectionSpec>& configSchema();

}  // namespace m3::config_schema
