C     DUMMY VARIABLE DO: one feature, prints  name => value
      CALL SETN(5, K)
      TYPE 10, K
   10 FORMAT($DUMMYN => $I5)
      END
      SUBROUTINE SETN(N, K)
      K = 0
      DO 20 I = 1, N
   20 K = K + 2
      RETURN
      END
