#pragma once
/// @file LinuxCNC numbered (#1..#5602) and named (#<name>, #<_global>) parameters, with the
/// scopes of O-word subroutine calls.

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace sp::gcode {

/// What LinuxCNC's read-only parameters tell of the interpreter's state as a line is read:
/// #<_x> #<_y> #<_z> (also #5420-#5422) and the modes (#<_metric>, #<_absolute>, ...). The
/// reader answers; names are upper case, as the line parser writes them.
class LiveParameters {
public:
    virtual ~LiveParameters() = default;
    /// False when `name` (starting with `_`) is not one of them.
    virtual bool value(const std::string& name, double& out) const = 0;
    /// X, Y or Z (axis 0–2) where the tool is, in program coordinates and units.
    virtual double position(int axis) const = 0;
};

class ParameterStore {
public:
    static constexpr int kMaxNumbered = 5602;
    /// #1 … #30 are a subroutine's own: its arguments, saved and restored around the call.
    static constexpr int kSubroutineParameters = 30;

    bool validNumber(int n) const { return n >= 1 && n <= kMaxNumbered; }
    double numbered(int n) const
    {
        if (n >= kCurrentX && n <= kCurrentX + 2 && m_live)
            return m_live->position(n - kCurrentX);
        return m_numbered[static_cast<std::size_t>(n)];
    }
    /// Where the read-only state parameters come from (none: they are not defined).
    void setLive(const LiveParameters* live) { m_live = live; }
    /// LinuxCNC's state parameters are read-only: #<_x> and the like cannot be assigned.
    bool readOnly(const std::string& name) const
    {
        double v = 0.0;
        return m_live && global(name) && m_live->value(name, v);
    }
    /// Returns false when the name is not defined. A name starting with `_` is global; any
    /// other is local to the subroutine call (or the main program) that assigned it.
    bool named(const std::string& name, double& value) const
    {
        if (m_live && global(name) && m_live->value(name, value))
            return true;
        const auto& scope = scopeOf(name);
        const auto it = scope.find(name);
        if (it == scope.end())
            return false;
        value = it->second;
        return true;
    }
    bool exists(const std::string& name) const { return readOnly(name) || scopeOf(name).count(name) != 0; }
    /// Whether the line being read assigns `name` before this point: LinuxCNC's interpreter
    /// then reads it on that line as defined, with its old value or 0 (the assignment takes
    /// effect after the line).
    bool assignedOnLine(const std::string& name) const
    {
        for (const auto& [pending, v] : m_pendingNamed)
            if (pending == name)
                return true;
        return false;
    }

    /// Assignments on a line take effect after the line has been read (RS274/NGC rule).
    void queueNumbered(int n, double v) { m_pendingNumbered.push_back({n, v}); }
    void queueNamed(std::string name, double v) { m_pendingNamed.push_back({std::move(name), v}); }
    void commit()
    {
        for (const auto& [n, v] : m_pendingNumbered)
            m_numbered[static_cast<std::size_t>(n)] = v;
        for (auto& [name, v] : m_pendingNamed)
            scopeOf(name)[std::move(name)] = v;
        m_pendingNumbered.clear();
        m_pendingNamed.clear();
    }
    void discardPending()
    {
        m_pendingNumbered.clear();
        m_pendingNamed.clear();
    }
    /// Sets a value at once (what a call or a return does, outside any line's assignments).
    void setNumbered(int n, double v) { m_numbered[static_cast<std::size_t>(n)] = v; }
    void setNamed(const std::string& name, double v) { scopeOf(name)[name] = v; }

    /// A subroutine call: #1 … #30 saved and set to the arguments (0 beyond them), a new scope
    /// for local named parameters.
    void enterCall(const std::vector<double>& arguments)
    {
        Frame f;
        for (int i = 0; i < kSubroutineParameters; ++i) {
            f.saved[static_cast<std::size_t>(i)] = m_numbered[static_cast<std::size_t>(i + 1)];
            m_numbered[static_cast<std::size_t>(i + 1)] =
                static_cast<std::size_t>(i) < arguments.size() ? arguments[static_cast<std::size_t>(i)] : 0.0;
        }
        m_frames.push_back(std::move(f));
    }
    /// The return: #1 … #30 and the caller's scope back.
    void leaveCall()
    {
        if (m_frames.size() <= 1)
            return;
        const Frame& f = m_frames.back();
        for (int i = 0; i < kSubroutineParameters; ++i)
            m_numbered[static_cast<std::size_t>(i + 1)] = f.saved[static_cast<std::size_t>(i)];
        m_frames.pop_back();
    }
    std::size_t callDepth() const { return m_frames.size() - 1; }

private:
    static constexpr int kCurrentX = 5420; ///< #5420-#5422: the current X, Y, Z
    using Scope = std::unordered_map<std::string, double>;
    struct Frame {
        std::array<double, kSubroutineParameters> saved{};
        Scope locals;
    };
    static bool global(const std::string& name) { return !name.empty() && name[0] == '_'; }
    const Scope& scopeOf(const std::string& name) const { return global(name) ? m_global : m_frames.back().locals; }
    Scope& scopeOf(const std::string& name) { return global(name) ? m_global : m_frames.back().locals; }

    std::vector<double> m_numbered = std::vector<double>(kMaxNumbered + 1, 0.0);
    Scope m_global;
    std::vector<Frame> m_frames = std::vector<Frame>(1);
    std::vector<std::pair<int, double>> m_pendingNumbered;
    std::vector<std::pair<std::string, double>> m_pendingNamed;
    const LiveParameters* m_live = nullptr;
};

} // namespace sp::gcode
