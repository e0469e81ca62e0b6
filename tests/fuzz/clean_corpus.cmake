# Empties a fuzzer's working corpus, so that every run starts from the seeds alone (with a fixed
# seed and run count, the same binary then makes the same run everywhere).
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
