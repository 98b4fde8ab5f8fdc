# batch: the manifest, the shards and the scheduler's variables, and batches of real sessions.
gamecomic_add_tests(batch_tests SOURCES batch_test.cpp manifest_test.cpp shard_test.cpp LIBS gc_batch LABEL e2e)
