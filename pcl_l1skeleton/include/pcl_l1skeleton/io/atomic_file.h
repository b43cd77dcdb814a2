/*
 * pcl_l1skeleton: L1-medial skeleton of point clouds (Huang et al., SIGGRAPH 2013).
 */
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace pcl
{
namespace l1skeleton
{
namespace io
{
/** \brief Name of the temporary file used to write path: `.<file name>.tmp.<process id>`
 *  in the folder of path, so that the final rename stays on one file system. */
std::string
temporaryPathFor(const std::string& path);

/** \brief Write a file so that path holds either its old content or the complete new one,
 *  never a partial file: write_temporary writes the whole file at the temporary path
 *  (temporaryPathFor), which is then renamed over path. On any failure (including an
 *  exception thrown by write_temporary) the temporary file is removed and path is left
 *  untouched.
 * \note Two threads of one process must not write the same path at the same time.
 * \param[in] path the file to create or replace
 * \param[in] write_temporary writes the file at the path it receives; returns false with
 *  its error set on failure
 * \param[out] error a message naming path when false is returned
 * \return true when path holds the new content */
bool
writeFileAtomically(
    const std::string& path,
    const std::function<bool(const std::string& temporary_path, std::string& error)>&
        write_temporary,
    std::string& error);

/** \brief writeFileAtomically through a binary std::ostream: write fills the stream, which
 *  is then flushed, closed and checked before the rename.
 * \param[in] path the file to create or replace
 * \param[in] write writes the content; returns false with its error set on failure
 * \param[out] error a message naming path when false is returned
 * \return true when path holds the new content */
bool
writeStreamAtomically(const std::string& path,
                      const std::function<bool(std::ostream& out, std::string& error)>& write,
                      std::string& error);

} // namespace io
} // namespace l1skeleton
} // namespace pcl
