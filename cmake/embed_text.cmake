# Writes a C++ source defining `const char <NAME>[]` with the bytes of the text file IN, as raw
# string literals of at most 16 KiB each (adjacent literals concatenate).
#   cmake -DIN=file.js -DOUT=file.cpp -DNAME=kViewerBundle -P embed_text.cmake
file(READ "${IN}" text)
string(FIND "${text}" ")embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )embed\"")
endif()
string(LENGTH "${text}" size)
set(body "")
set(at 0)
while(at LESS size)
  string(SUBSTRING "${text}" ${at} 16384 piece)
  string(APPEND body "R\"embed(${piece})embed\"\n")
  math(EXPR at "${at} + 16384")
endwhile()
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by cmake/embed_text.cmake: do not edit.\nnamespace arflow {\nextern const char ${NAME}[];\nconst char ${NAME}[] =\n${body};\n}  // namespace arflow\n")
file(RENAME "${OUT}.tmp" "${OUT}")
