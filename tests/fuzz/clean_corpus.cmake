# Empties a fuzzer's working corpus, so that every run starts from the seeds alone.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
