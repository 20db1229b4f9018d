# Script mode helper of autoexp_embed_text: writes IN's bytes as a C++ string constant.
file(READ "${IN}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${content}")
file(WRITE "${OUT}" "// Generated from ${IN}; do not edit.\nnamespace ${NS} {\nstatic const char kData[] = {${bytes} '\\0'};\nextern const char* const ${SYMBOL} = kData;\n}\n")
