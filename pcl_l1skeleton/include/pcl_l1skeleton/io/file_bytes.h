/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Check that path is an existing regular file (or a link to one). Folders are
 *  refused with a clear message, devices and pipes because they could be endless.
 * \param[in] path the file
 * \param[out] error "<path>: file not found" and the like when false is returned
 * \return true when path can be read as a file */
bool
checkRegularFile(const std::string& path, std::string& error);

/** \brief Read a whole regular file (checked with checkRegularFile) into memory.
 * \param[in] path the file
 * \param[out] bytes its content
 * \param[out] error a message naming path when false is returned
 * \return false when the file is missing, not a regular file, or cannot be read */
bool
readFileBytes(const std::string& path, std::string& bytes, std::string& error);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
