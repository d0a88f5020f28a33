#pragma once
// What every aquapool command line takes to reach a pool server: "--server HOST:PORT"
// and "--token-file FILE". One parser, so that every binary accepts the same forms
// and says the same thing about a bad one.

#include <string>

#include "client/client.hpp"

namespace aquapool::client {

// Options for HOST:PORT (an IPv6 host in brackets: [::1]:7400) and the token in
// `token_file` (none when empty). Throws ProtocolError(InvalidArgument) naming the
// bad address or the unreadable file.
ClientOptions options_for_server(const std::string& server, const std::string& token_file);

// The file's text without trailing newlines (editors add one).
std::string read_token_file(const std::string& path);

}  // namespace aquapool::client
