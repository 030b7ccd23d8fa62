#pragma once
// The parts of the atomic save (file_io.cpp) that tests reach directly: the save with a chosen
// kind of temporary (the named one is otherwise used only where the file system has no
// O_TMPFILE), and the naming and removal of the temporaries a killed save leaves.

#include <string>
#include <string_view>

namespace ergon::detail {

/// Where a save writes the new content before it replaces the file.
enum class SaveTemporary : int {
  Unnamed,  ///< O_TMPFILE in the file's directory, linked under a name only at the end
  Named,    ///< a named file FILE.tmp-XXXXXX in the directory from the start
};

/// writeFileAtomically with the kind of temporary given; Unnamed falls back to Named where the
/// file system cannot make unnamed files.
void writeFileAtomically(const std::string& path, const std::string& content,
                         SaveTemporary temporary);

/// True when `entry` is the name of a save temporary of the file `fileName` of the same
/// directory: `fileName` + ".tmp-" + 6 letters or digits.
bool isSaveTemporaryName(std::string_view entry, std::string_view fileName);

/// Removes the save temporaries of `fileName` in `directory` that no save holds any more
/// (regular files of this user with one link, whose lock is free); returns how many. Never
/// throws.
int removeStaleSaveTemporaries(const std::string& directory, const std::string& fileName);

}  // namespace ergon::detail
