// What ffprobe (Debian's ffmpeg package) reads in an animation file, for the tests of the
// animation export (host/animation.h): the first video stream's codec, size and decoded frames.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

namespace deco::test {

struct VideoProbe {
  std::string codec;  // "vp9", "h264", "gif"; empty when ffprobe found no video stream
  int width = 0, height = 0, frames = 0;
};

inline VideoProbe probeVideo(const std::filesystem::path& file) {
  std::string command = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                        "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
                        file.string() + "' 2>&1";
  std::string text;
  if (std::FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
    pclose(pipe);
  }
  std::map<std::string, std::string> fields;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (size_t eq = line.find('='); eq != std::string::npos) fields[line.substr(0, eq)] = line.substr(eq + 1);
  return {fields["codec_name"], std::atoi(fields["width"].c_str()), std::atoi(fields["height"].c_str()),
          std::atoi(fields["nb_read_frames"].c_str())};
}

}  // namespace deco::test
