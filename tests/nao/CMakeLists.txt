gaitforge_add_test(nao_tests SOURCES joints_test.cpp LIBS gaitforge_nao)
