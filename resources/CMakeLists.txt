# Resources: the bundled sample (resources/samples/vase.ngc, made by
# tests/tools/program_generator.cpp). The Qt resource file comes with the GUI.
