C     DO STEP: one feature, prints  name => value
      K = 0
      DO 20 I = 1, 10, 3
   20 K = K + I
      TYPE 10, K
   10 FORMAT($DOSTEP => $I5)
      STOP
      END
