C     DO NESTED: one feature, prints  name => value
      K = 0
      DO 30 I = 1, 3
      DO 20 J = 1, 4
   20 K = K + 1
   30 CONTINUE
      TYPE 10, K
   10 FORMAT($NESTED => $I5)
      STOP
      END
