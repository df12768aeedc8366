# Writes OUTPUT, a C++ file holding every shader stage under SHADER_DIR
# (NAME.vert.glsl, NAME.frag.glsl) as a string literal
# liondance::shader_source::kNameVert / kNameFrag (shaders.h declares them).
# A line `#include "FILE.glsl"` is replaced by that file of SHADER_DIR (GLSL
# has no includes); `#version` and the variants' defines are put in front at
# run time (shaders.cpp). Run by the build:
#   cmake -DSHADER_DIR=... -DOUTPUT=... -P embed_shaders.cmake
cmake_minimum_required(VERSION 3.16)

file(GLOB stages RELATIVE ${SHADER_DIR} ${SHADER_DIR}/*.vert.glsl ${SHADER_DIR}/*.frag.glsl)
list(SORT stages)
set(delimiter "liondance_glsl")
set(out "// Generated from offscreen/shaders by offscreen/cmake/embed_shaders.cmake: edit the .glsl files.\n")
string(APPEND out "#include \"shaders.h\"\n\nnamespace liondance::shader_source {\n")
foreach(stage IN LISTS stages)
  file(READ ${SHADER_DIR}/${stage} text)
  string(REGEX MATCHALL "#include \"[A-Za-z0-9_.]+\"\n" includes "${text}")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "#include \"([A-Za-z0-9_.]+)\"\n" "\\1" name "${line}")
    if(NOT EXISTS ${SHADER_DIR}/${name})
      message(FATAL_ERROR "${stage} includes ${name}, which is not in ${SHADER_DIR}")
    endif()
    file(READ ${SHADER_DIR}/${name} included)
    string(REPLACE "${line}" "${included}" text "${text}")
  endforeach()
  if(text MATCHES "#include")
    message(FATAL_ERROR "${stage}: an #include left after one level (included files include nothing)")
  endif()
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${stage} holds the literal's delimiter ${delimiter}")
  endif()
  # color.vert.glsl -> kColorVert
  string(REGEX REPLACE "\\.glsl$" "" base "${stage}")
  string(REPLACE "." ";" words "${base}")
  string(REPLACE "_" ";" words "${words}")
  set(symbol "k")
  foreach(word IN LISTS words)
    string(SUBSTRING "${word}" 0 1 first)
    string(SUBSTRING "${word}" 1 -1 rest)
    string(TOUPPER "${first}" first)
    string(APPEND symbol "${first}${rest}")
  endforeach()
  string(APPEND out "\nextern const char* const ${symbol};\nconst char* const ${symbol} = R\"${delimiter}(${text})${delimiter}\";\n")
endforeach()
string(APPEND out "\n}  // namespace liondance::shader_source\n")
# Written only when it changes, so an unchanged shader rebuilds nothing.
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL out)
  file(WRITE ${OUTPUT} "${out}")
endif()
