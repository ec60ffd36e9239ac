// Column matching shared by the particle-table readers.
#include "io/column_map.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace granpipe {

namespace {

std::string quoted_names(const std::vector<std::string>& names) {
    std::string list;
    for (const auto& n : names) list += fmt::format("{}'{}'", list.empty() ? "" : ", ", n);
    return list;
}

}  // namespace

bool is_pandas_index_column(std::string_view name, std::size_t position) {
    return position == 0 && (name.empty() || name == "Unnamed: 0");
}

ColumnMap::ColumnMap(std::span<const std::string_view> header, std::span<const KnownColumn> known,
                     std::string_view where)
    : field_(known.size()), width_(header.size()) {
    for (const KnownColumn& k : known)
        known_names_ += fmt::format("{}{}", known_names_.empty() ? "" : ", ", k.name);
    for (std::size_t f = 0; f < header.size(); ++f) {
        const std::string_view name = header[f];
        std::optional<std::size_t> column;
        for (std::size_t k = 0; k < known.size(); ++k)
            if (known[k].name == name) column = k;
        if (!column) {
            if (!is_pandas_index_column(name, f)) ignored_.emplace_back(name);
            continue;
        }
        if (field_[*column])
            throw InputError(fmt::format("{}: column '{}' appears twice", where, name));
        field_[*column] = f;
    }
    std::vector<std::string> missing, required;
    for (std::size_t k = 0; k < known.size(); ++k) {
        if (!known[k].required) continue;
        required.emplace_back(known[k].name);
        if (!field_[k]) missing.emplace_back(known[k].name);
    }
    if (!missing.empty()) {
        throw InputError(fmt::format("{}: missing column{} {} (required: {})", where,
                                     missing.size() > 1 ? "s" : "", quoted_names(missing),
                                     quoted_names(required)));
    }
}

std::optional<std::string> ColumnMap::warning(std::string_view source) const {
    if (ignored_.empty()) return {};
    return fmt::format("{}: ignored column{} {} (known: {})", source,
                       ignored_.size() > 1 ? "s" : "", quoted_names(ignored_), known_names_);
}

}  // namespace granpipe
