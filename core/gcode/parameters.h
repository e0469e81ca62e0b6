#pragma once
/// @file LinuxCNC numbered (#1..#5602) and named (#<name>, #<_global>) parameters.

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace sp::gcode {

class ParameterStore {
public:
    static constexpr int kMaxNumbered = 5602;

    bool validNumber(int n) const { return n >= 1 && n <= kMaxNumbered; }
    double numbered(int n) const { return m_numbered[static_cast<std::size_t>(n)]; }
    /// Returns false when the name is not defined.
    bool named(const std::string& name, double& value) const
    {
        const auto it = m_named.find(name);
        if (it == m_named.end())
            return false;
        value = it->second;
        return true;
    }
    bool exists(const std::string& name) const { return m_named.count(name) != 0; }

    /// Assignments on a line take effect after the line has been read (RS274/NGC rule).
    void queueNumbered(int n, double v) { m_pendingNumbered.push_back({n, v}); }
    void queueNamed(std::string name, double v) { m_pendingNamed.push_back({std::move(name), v}); }
    void commit()
    {
        for (const auto& [n, v] : m_pendingNumbered)
            m_numbered[static_cast<std::size_t>(n)] = v;
        for (auto& [name, v] : m_pendingNamed)
            m_named[std::move(name)] = v;
        m_pendingNumbered.clear();
        m_pendingNamed.clear();
    }
    void discardPending()
    {
        m_pendingNumbered.clear();
        m_pendingNamed.clear();
    }

private:
    std::vector<double> m_numbered = std::vector<double>(kMaxNumbered + 1, 0.0);
    std::unordered_map<std::string, double> m_named;
    std::vector<std::pair<int, double>> m_pendingNumbered;
    std::vector<std::pair<std::string, double>> m_pendingNamed;
};

} // namespace sp::gcode
