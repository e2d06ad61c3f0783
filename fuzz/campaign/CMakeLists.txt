# fuzz/campaign/: the campaign reader (and through it the WAMIT reader) on arbitrary input.
ctvsim_add_fuzzer(campaign_parser SOURCES campaign_parser_fuzzer.cpp LIBS ctvsim_campaign)
# The vessel and landing readers under a fixed campaign (seed corpus: the shipped vessel and landing).
ctvsim_add_fuzzer(vessel_landing_reader SOURCES vessel_landing_reader_fuzzer.cpp LIBS ctvsim_campaign)
