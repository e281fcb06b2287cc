/* The app's pipeline header, named by PIPELINE_HEADER (sw/apps/CMakeLists.txt):
 * every source of the stereo pipeline driver includes it through here. */
#ifndef STEREO_PIPELINE_PIPELINE_HEADER_H
#define STEREO_PIPELINE_PIPELINE_HEADER_H

#define PIPE_STR(x) #x
#define PIPE_XSTR(x) PIPE_STR(x)
#include PIPE_XSTR(PIPELINE_HEADER)

#endif
