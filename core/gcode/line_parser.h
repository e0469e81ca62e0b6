#pragma once
/// @file One G-code line: comment stripping, words, values, LinuxCNC expressions and parameters.
/// Internal to the reader; exposed for tests.

#include "core/gcode/parameters.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sp::gcode {

/// A line with comments and white space removed and letters upper-cased (RS274/NGC ignores
/// white space and case outside comments, so `X 1 . 5` is `X1.5`). `columns[i]` is the 1-based
/// source column of `chars[i]`.
struct NormalizedLine {
    std::string chars;
    std::vector<std::uint32_t> columns;
    bool hasComment = false;
    /// A comment LinuxCNC acts on: (MSG,…), (DEBUG,…), (PRINT,…), (LOG…), (PROBEOPEN …),
    /// (PROBECLOSE). Its block runs where it is written: it is never fitted away.
    bool executedComment = false;
    std::uint32_t unclosedCommentColumn = 0; ///< non-zero: a `(` without `)` starts here

    void normalize(std::string_view line);
    std::uint32_t columnAt(std::size_t i) const
    {
        return i < columns.size() ? columns[i]
                                  : (columns.empty() ? 1u : columns.back() + 1u);
    }
};

/// The words of one line. G and M codes may repeat; other letters may not.
struct Words {
    static constexpr int kMaxCodes = 16;
    std::array<double, 26> value{};
    std::array<std::uint32_t, 26> column{};
    std::uint32_t present = 0; ///< bit (letter − 'A')
    std::array<int, kMaxCodes> gCodes{};      ///< G number × 10, rounded (G38.2 → 382)
    std::array<std::uint32_t, kMaxCodes> gColumns{};
    int gCount = 0;
    std::array<int, kMaxCodes> mCodes{};
    std::array<std::uint32_t, kMaxCodes> mColumns{};
    int mCount = 0;
    bool programNumber = false; ///< the line is an `O` program number
    /// LinuxCNC's polar coordinates in the XY plane: `@` distance, `^` angle [degrees].
    bool hasPolarDistance = false, hasPolarAngle = false;
    double polarDistance = 0.0, polarAngle = 0.0;
    std::uint32_t polarColumn = 0; ///< column of the first polar word

    bool has(char letter) const { return (present >> (letter - 'A')) & 1u; }
    double get(char letter) const { return value[static_cast<std::size_t>(letter - 'A')]; }
    std::uint32_t col(char letter) const { return column[static_cast<std::size_t>(letter - 'A')]; }
    void clear()
    {
        present = 0;
        gCount = 0;
        mCount = 0;
        programNumber = false;
        hasPolarDistance = hasPolarAngle = false;
    }
};

/// Parses the words of a normalised line, evaluating expressions against `params`. Parameter
/// assignments are queued in `params` (committed by the caller after the line).
class LineParser {
public:
    explicit LineParser(ParameterStore& params) : m_params(params) {}

    /// Returns false on the first error; errorColumn()/errorMessage() say where and why.
    /// `flagWords`: a letter may stand without a value (3D-printer firmware parameters such as
    /// `M84 X Y E`); it then reads as 0.
    bool parse(const NormalizedLine& line, std::size_t startIndex, Words& words,
               bool flagWords = false);

    std::uint32_t errorColumn() const { return m_errorColumn; }
    const std::string& errorMessage() const { return m_errorMessage; }

    /// Evaluates a standalone value (number, [expression], #parameter, function) for tests.
    bool evaluate(const NormalizedLine& line, double& out);
    /// Evaluates the value starting at `pos` of the line and moves `pos` past it (the arguments
    /// and conditions of O-word statements).
    bool evaluateAt(const NormalizedLine& line, std::size_t& pos, double& out);

private:
    bool fail(std::size_t at, std::string message);
    bool parseAssignment();
    bool parsePolarWord(Words& words);
    bool addCode(Words& words, char c, double v, std::size_t letterAt);
    bool parseRealValue(double& out);
    bool parseNumber(double& out);
    bool parseBracketExpression(double& out);
    bool parseBinary(int level, double& out);
    bool parseOperand(double& out);
    bool parseParameterRef(double& out);
    bool parseParameterTarget(int& number, std::string& name);
    bool parseFunction(double& out);
    bool parseName(std::string& name);
    bool matchOperator(int level, int& op);
    char peek(std::size_t ahead = 0) const
    {
        const std::size_t i = m_pos + ahead;
        return i < m_line->chars.size() ? m_line->chars[i] : '\0';
    }

    ParameterStore& m_params;
    const NormalizedLine* m_line = nullptr;
    std::size_t m_pos = 0;
    int m_depth = 0;
    std::uint32_t m_errorColumn = 0;
    std::string m_errorMessage;
};

} // namespace sp::gcode
