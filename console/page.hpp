#pragma once
// The console's two pages, plain HTML, CSS and JavaScript compiled into the binary:
// nothing is built and nothing is fetched from anywhere but the console itself.
//
// The room page (/) opens a WebSocket to /ws?width=W and shows each display as the
// room message lays it out (a CSS grid of columns × rows), its newest thumbnail and,
// under it, its health; the message formats are in websocket_push.hpp. For tests and
// benches each tile carries data-first-frame, data-frame, data-images and the
// data-stale / data-out-of-step state; #latency carries the glass-to-page samples'
// data-p50 / data-p99 / data-samples (ms).
//
// The login page (/login) signs the console's challenge with the token the operator
// types in (login_gate.hpp), in the page's own SHA-256: a console reached over plain
// HTTP is not a secure context, so the browser's WebCrypto is not there.

#include <string_view>

namespace aquapool::console {

std::string_view console_page();
std::string_view login_page();

}  // namespace aquapool::console
