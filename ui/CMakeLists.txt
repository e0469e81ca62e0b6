# The Qt Widgets desktop application is issue 6; nothing is built here yet.
