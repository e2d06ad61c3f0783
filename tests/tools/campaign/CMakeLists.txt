# tests/tools/campaign/: the campaign reader and its validation rules.
ctvsim_add_doctest(test_campaign
  SOURCES campaign_reader_test.cpp sea_state_reader_test.cpp vessel_reader_test.cpp landing_reader_test.cpp
          json_document_test.cpp fingerprint_test.cpp object_reader_test.cpp shipped_campaigns_test.cpp
          case_memory_test.cpp
  # NO_SANITIZE: under ASan this suite ends in a SEGV inside the sanitizer (see the issue 2 note).
  LIBS ctvsim_campaign NO_SANITIZE)
