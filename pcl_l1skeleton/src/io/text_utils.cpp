/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#include <pcl_l1skeleton/io/text_utils.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
namespace
{
/** std::from_chars over the whole token, which may start with one '+' (some writers emit
 *  it; from_chars refuses it). ptr is null when the token is not one number. */
template <typename T>
std::from_chars_result
fromCharsWhole(std::string_view token, T& value)
{
  if (!token.empty() && token.front() == '+')
    token.remove_prefix(1);
  if (token.empty() || token.front() == '+')
    return {nullptr, std::errc::invalid_argument};
  const char* const end = token.data() + token.size();
  std::from_chars_result result = std::from_chars(token.data(), end, value);
  if (result.ptr != end)
    result.ptr = nullptr;
  return result;
}
} // namespace

bool
parseDouble(std::string_view token, double& value)
{
  const std::from_chars_result result = fromCharsWhole(token, value);
  return result.ptr != nullptr && result.ec == std::errc();
}

bool
parseFloat(std::string_view token, float& value)
{
  const std::from_chars_result result = fromCharsWhole(token, value);
  if (result.ptr == nullptr)
    return false;
  if (result.ec == std::errc())
    return true;
  // Out of range is also a number below half the smallest subnormal float (1e-50): that
  // one is zero, the nearest float, as in the text a writer of doubles leaves.
  double wide = 0.0;
  if (result.ec != std::errc::result_out_of_range || !parseDouble(token, wide) ||
      !(std::abs(wide) < static_cast<double>(std::numeric_limits<float>::min())))
    return false;
  value = static_cast<float>(wide);
  return true;
}

bool
parseInteger(std::string_view token, std::int64_t& value)
{
  const std::from_chars_result result = fromCharsWhole(token, value);
  return result.ptr != nullptr && result.ec == std::errc();
}

bool
parseInteger(std::string_view token, std::uint64_t& value)
{
  const std::from_chars_result result = fromCharsWhole(token, value);
  return result.ptr != nullptr && result.ec == std::errc();
}

bool
parseUnsigned(std::string_view token, std::uint64_t& value)
{
  if (token.empty() || token.front() < '0' || token.front() > '9')
    return false;
  const char* const end = token.data() + token.size();
  const std::from_chars_result result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool
toFloat(double value, float& result)
{
  constexpr double max_float = static_cast<double>(std::numeric_limits<float>::max());
  if (std::isfinite(value) && std::abs(value) > max_float)
    return false;
  result = static_cast<float>(value);
  return true;
}

void
appendFloat(std::string& out, float value)
{
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0.0f ? "inf" : "-inf";
    return;
  }
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void
appendInt(std::string& out, long long value)
{
  char buffer[24];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

std::vector<std::string_view>
splitWords(std::string_view line)
{
  std::vector<std::string_view> words;
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t begin = line.find_first_not_of(" \t\r", pos);
    if (begin == std::string_view::npos)
      break;
    std::size_t end = line.find_first_of(" \t\r", begin);
    if (end == std::string_view::npos)
      end = line.size();
    words.push_back(line.substr(begin, end - begin));
    pos = end;
  }
  return words;
}

std::string
excerpt(std::string_view text)
{
  constexpr std::size_t max_length = 40;
  std::string shown;
  for (std::size_t i = 0; i < text.size() && i < max_length; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    shown += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (text.size() > max_length)
    shown += "...";
  return shown;
}

} // namespace io
} // namespace l1skeleton
} // namespace pcl
