* pop_loop.s -- an image for `sds920 bench`: the floating-point POP pattern of
* bench_cpu.cpp's BM_PopLoop (POP, vector BRU, EAX* 0, indexed operands, BRR 0),
* 200 x 16384 passes, then HLT. bench/CMakeLists.txt assembles, links and runs it.
LDP    POPD 0125
       AORG 0125
       BRU  PLDP
       AORG 01000
START  LDX  N
LOOP   LDP  X1
       MIN  COUNT
       BRX  LOOP
       SKR  OUTER
       BRU  START
       HLT
N      DATA 077740000
OUTER  DATA 199
COUNT  DATA 0
X1     DATA 1,2
PLDP   STX  SAVE
       EAX* 0
       LDA  1,2
       LDB  0,2
       LDX  SAVE
       BRR  0
SAVE   DATA 0
       END  START
