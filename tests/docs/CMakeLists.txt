# Every link and anchor in README.md and docs/*.md resolves: reads the sources in place.
tessera_add_test(test_docs_links SOURCES DocsLinksTest.cpp)
