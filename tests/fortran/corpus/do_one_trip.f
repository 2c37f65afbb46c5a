C     DO ONE TRIP: one feature, prints  name => value
      K = 0
      N = 0
      DO 20 I = 5, N
   20 K = K + 1
      TYPE 10, K
   10 FORMAT($ONETRIP => $I5)
      STOP
      END
