/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Parse a whole token as a decimal number ("3", "-2.5e3", "+1", "nan", "inf"),
 *  independently of the global locale (std::from_chars).
 * \param[in] token the text, without surrounding blanks
 * \param[out] value the number read
 * \return false when token is empty or not entirely a number */
bool
parseDouble(std::string_view token, double& value);

/** \brief Parse a whole token as a float, like parseDouble but rounded once, straight to
 *  the nearest float (parsing a double first and rounding that could be one float off).
 * \param[in] token the text, without surrounding blanks
 * \param[out] value the number read
 * \return false when token is empty, not entirely a number, or a finite number beyond the
 *  float range (numbers too small for a float read as zero) */
bool
parseFloat(std::string_view token, float& value);

/** \brief Parse a whole token as a decimal integer that fits the type, with one leading '+'
 *  allowed as in parseDouble (a '-' only for the signed type).
 * \param[in] token the text, without surrounding blanks
 * \param[out] value the number read
 * \return false when token is empty, not entirely an integer, or out of the type's range */
bool
parseInteger(std::string_view token, std::int64_t& value);
bool
parseInteger(std::string_view token, std::uint64_t& value);

/** \brief Parse a whole token as a non-negative decimal integer that fits 64 bits.
 * \param[in] token the text, digits only
 * \param[out] value the number read
 * \return false on anything else (sign, spaces, overflow) */
bool
parseUnsigned(std::string_view token, std::uint64_t& value);

/** \brief Convert to float, refusing finite values beyond the float range (the cast would
 *  be undefined behaviour). NaN and infinities are kept.
 * \param[in] value the double value
 * \param[out] result value rounded to float
 * \return false when value is finite but outside [-FLT_MAX, FLT_MAX] */
bool
toFloat(double value, float& result);

/** \brief Append the shortest decimal text that reads back as exactly value ("nan" and
 *  "inf" for non-finite values), independent of the locale. */
void
appendFloat(std::string& out, float value);

/** \brief Append an integer in decimal. */
void
appendInt(std::string& out, long long value);

/** \brief Split a line into words separated by runs of spaces, tabs and carriage returns.
 * \return views into line, in order */
std::vector<std::string_view>
splitWords(std::string_view line);

/** \brief A short, printable excerpt of some text for error messages (at most 40 bytes,
 *  control and non-ASCII bytes shown as '?'). */
std::string
excerpt(std::string_view text);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
