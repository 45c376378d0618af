// The object that carries the command-line tools' precompiled CLI11 header (tools/CMakeLists.txt):
// CLI11 is header-only, and each tool's main spent some 20 s reading it.
