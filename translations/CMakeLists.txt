# Translations (splinepost_<lang>.ts) come with the GUI's strings (issue 6).
