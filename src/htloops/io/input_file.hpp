// Every file htloops reads is checked first: it must be a regular file (or a link to one).
// A FIFO blocks its reader until someone writes, a device such as /dev/zero never ends:
// either would hang the run or fill the memory, so both are refused with a message.
#pragma once

#include <string>

namespace htloops {

// Throws Error(Unreadable), "<path>: cannot read: ..." when `path` does not exist, is a
// folder, or is not a regular file (FIFO, device, socket). `what` names the file in the
// message ("a mesh file", "a JSON file", ...).
void require_regular_input(const std::string& path, const std::string& what);

// The same for a file another file refers to (a volume header's detached data):
// "<header>: <data file>: cannot read: ..." (Unreadable).
void require_regular_data_file(const std::string& header, const std::string& data_file);

}  // namespace htloops
