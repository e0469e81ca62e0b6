# The .ts files here are compiled by ui/CMakeLists.txt (qt5_add_translation) and embedded.
