#pragma once

namespace ego::cli {

// One function per subcommand. argv[0] is the subcommand's name.
int RunProbe(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunSynth(int argc, char** argv);
int RunEgomotion(int argc, char** argv);
int RunSegment(int argc, char** argv);
int RunStairs(int argc, char** argv);
int RunTrain(int argc, char** argv);
int RunFastForward(int argc, char** argv);
int RunGaze(int argc, char** argv);
int RunReport(int argc, char** argv);
int RunDemo(int argc, char** argv);

}  // namespace ego::cli
