# Packaging (CPack DEB, desktop file, AppStream, man page) is issue 7.
