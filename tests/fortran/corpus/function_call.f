C     FUNCTION CALL: one feature, prints  name => value
      I = ISQ(6)
      TYPE 10, I
   10 FORMAT($FUNC => $I5)
      END
      FUNCTION ISQ(N)
      ISQ = N*N
      RETURN
      END
