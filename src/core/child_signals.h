// The signals a child process that deco spawns (posix_spawn: a studio session, ffmpeg) starts
// with, whatever the parent set for itself: none blocked (`deco` blocks SIGINT and SIGTERM until
// its handlers are in place, apps/deco/main.cpp) and the default action of SIGINT, SIGTERM,
// SIGPIPE, SIGCHLD and SIGHUP (the parent may ignore SIGPIPE while it writes to a pipe).
#pragma once

#include <signal.h>
#include <spawn.h>

namespace deco {

// Sets them on `attr`; returns the flags posix_spawnattr_setflags needs for them.
inline short defaultChildSignals(posix_spawnattr_t& attr) {
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD, SIGHUP}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  return POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
}

}  // namespace deco
