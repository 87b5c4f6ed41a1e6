// LogLevel: the severity of a message a scriptal or an environment sends to the host's log
// (Engine.message / warning / error, EnvironmentHost::log).
#pragma once

namespace deco {

enum class LogLevel { Message, Warning, Error };

}  // namespace deco
