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
//
// smallHeapSize: how much a virtual machine allocates before its first garbage collection, and
// the least it lets its heap grow to after one. JavaScriptCore's 1 MiB counts the 512 kB RenderAPI
// command buffer (script/command_buffer.h) that every runtime hands it at boot and JavaScriptCore
// can never free, so the prelude and a scriptal's top level reached it before their first step:
// loop-subdivision.js, cga-box.js, lsystem-context.js and the scriptals of scriptals/3d collected
// once while they loaded (2-3 ms of a 50 ms start-up, `JSC_logGC=1`: "Requesting GC because bytes
// allocated this cycle: 1060366 exceed bytes allowed: 1048576 ... oversized bytes: 524384").
// With 4 MiB none does; a run's resident memory is the same (its heap outgrows that in a few
// steps, from when on the heap's own size sets the next collection).
//
// thresholdForJITAfterWarmUp: how much a function runs in the interpreter (a call counts 15, a
// loop iteration 1) before the baseline JIT compiles it. JavaScriptCore's 500 is reached at boot
// by every function called some 35 times: loop-subdivision.js's mesh of 8 vertices compiled five
// (Topology's moduleId first), and that first compile costs a start-up ~4 ms of CPU, most of it
// the compiler threads' start and their locks, not the compile (~0.6 ms on the JS thread with
// JSC_useConcurrentJIT=0). With 2000 (1800 was the least that compiled nothing there) the
// start-ups of scriptals/paper and of 3d/building.js and 3d/streamers.js compile nothing; a
// function called in every step is compiled in the first steps instead.
#pragma once

namespace deco {

// Sets the options in the environment, once; after the first virtual machine started it has no
// effect.
void chooseJavaScriptCoreOptions();

}  // namespace deco
