C     DO LOOP: one feature, prints  name => value
      K = 0
      DO 20 I = 1, 10
   20 K = K + I
      TYPE 10, K, I
   10 FORMAT($DOSUM => $2I5)
      STOP
      END
