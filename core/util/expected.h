#pragma once
/// @file Expected<T>: a value or an Error. Core's algorithms return it; exceptions never cross
/// core's API.

#include "core/util/error.h"

#include <cassert>
#include <utility>
#include <variant>

namespace sp::util {

template <class T>
class [[nodiscard]] Expected {
public:
    Expected(T value) : m_state(std::in_place_index<0>, std::move(value)) {}
    Expected(Error error) : m_state(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return m_state.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { assert(ok()); return std::get<0>(m_state); }
    const T& value() const& { assert(ok()); return std::get<0>(m_state); }
    T&& value() && { assert(ok()); return std::get<0>(std::move(m_state)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { assert(!ok()); return std::get<1>(m_state); }
    Error&& takeError() { assert(!ok()); return std::get<1>(std::move(m_state)); }

private:
    std::variant<T, Error> m_state;
};

/// Shorthand for building an Error in a return statement.
inline Error makeError(ErrorCode code, std::string message, std::vector<Diagnostic> diagnostics = {})
{
    return Error{code, std::move(message), std::move(diagnostics)};
}

} // namespace sp::util
