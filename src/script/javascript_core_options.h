// The JavaScriptCore options every script runtime runs with. They are read from the process
// environment (JSC_<option>) when the first virtual machine starts and are frozen from then on,
// so they are chosen before that, in the environment: an option the user set there stays theirs.
//
// usePollingTraps: the step budget's poll (ScriptRuntime's execution time limit) stops running
// code through VM traps. By default JavaScriptCore delivers a trap with a signal, and throws the
// optimised code of every function on the stack away to reach it; with polling traps the
// optimised code checks for the trap itself and is kept: a hot function running within one call
// into JS is compiled once instead of after every poll. A poll still throws away the optimised
// code of the functions on the stack when it comes (JSC_dumpDisassembly=1 logs "Jettisoning …
// due to JettisonDueToVMTraps"), so ScriptRuntime polls only when a budget is due to run out
// (RuntimeOptions::pollSeconds).
#pragma once

namespace deco {

// Sets the options in the environment, once; after the first virtual machine started it has no
// effect.
void chooseJavaScriptCoreOptions();

}  // namespace deco
