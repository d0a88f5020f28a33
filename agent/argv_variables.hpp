#pragma once
// What an agent puts in place of two words in a start request's arguments: ${FILES},
// the process's own folder (where the request's `files` are written), and
// ${TOKEN_FILE}, the token file the agent holds itself (wherever that host keeps it).
// The room's plan writes them; the agent substitutes them.

namespace aquapool::agent {

inline constexpr const char* kFilesVariable = "${FILES}";
inline constexpr const char* kTokenFileVariable = "${TOKEN_FILE}";

}  // namespace aquapool::agent
