// A part of a result that was computed or says why not. In a file it is the part's own
// keys with "available": true, or {"available": false, "reason": "..."}; a reader asks
// available() before it looks inside (analysis.json, ensemble.json and twin.json hold
// sections that a short run cannot fill).
#pragma once

#include <exception>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "analysis/json_record.hpp"

namespace granpipe {

template <typename T>
class Section {
  public:
    /// Not available, for no reason given yet (a target for reading or assignment).
    Section() = default;
    /// A computed part.
    Section(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
    static Section unavailable(std::string reason) {
        Section s;
        s.reason_ = std::move(reason);
        return s;
    }

    bool available() const { return value_.has_value(); }
    /// The part; only when available().
    const T& operator*() const { return *value_; }
    T& operator*() { return *value_; }
    const T* operator->() const { return &*value_; }
    T* operator->() { return &*value_; }
    /// The part, or nullptr when it is not available.
    const T* get() const { return value_ ? &*value_ : nullptr; }
    /// Why the part is not available (empty when it is).
    const std::string& reason() const { return reason_; }

  private:
    std::optional<T> value_;
    std::string reason_;
};

/// A part that extends a struct of the analysis library (FlowSection: JamDetection with
/// more fields): `base` in it, the added fields at their defaults.
template <typename Part, typename Base>
Part extended(Base base) {
    Part part{};
    static_cast<Base&>(part) = std::move(base);
    return part;
}

/// Runs `compute`; a part that cannot be computed (it throws) says why instead of failing
/// the rest of the result.
template <typename Compute>
auto computed_section(Compute&& compute) -> Section<std::decay_t<decltype(compute())>> {
    using Part = std::decay_t<decltype(compute())>;
    try {
        return Section<Part>(compute());
    } catch (const std::exception& e) {
        return Section<Part>::unavailable(e.what());
    }
}

template <typename T>
void to_json(nlohmann::json& j, const Section<T>& s) {
    if (s.available()) {
        j = *s;
        j["available"] = true;
    } else {
        j = nlohmann::json{{"available", false}, {"reason", s.reason()}};
    }
}

template <typename T>
void from_json(const nlohmann::json& j, Section<T>& s) {
    bool available = false;
    json_record::get(j, "available", available);
    if (available) {
        T value;
        json_record::read(j, value);
        s = Section<T>(std::move(value));
    } else {
        std::string reason;
        json_record::get(j, "reason", reason);
        s = Section<T>::unavailable(std::move(reason));
    }
}

}  // namespace granpipe
